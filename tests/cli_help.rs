//! Every option of every command has a `--help` line (issue 13 item 6): walks the command tree
//! from `hopfcert --help` and checks that each option, argument and subcommand is described.

use std::process::Command;

fn help(path: &[String]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_hopfcert"))
        .args(path)
        .arg("--help")
        .env("COLUMNS", "200")
        .output()
        .unwrap();
    assert!(o.status.success(), "{path:?} --help failed");
    String::from_utf8(o.stdout).unwrap()
}

/// The entries of a `--help` section ("Commands:" or "Options:"): (name, described). An entry
/// is described on its own line (after two spaces) or, in clap's next-line layout, by the more
/// indented lines below it.
fn section(text: &str, title: &str) -> Vec<(String, bool)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut inside = false;
    let indent = |l: &str| l.len() - l.trim_start().len();
    for (k, line) in lines.iter().enumerate() {
        if line.ends_with(':') && !line.starts_with(' ') {
            inside = *line == title;
            continue;
        }
        let body = line.trim_start();
        // entries start at column 2 (6 for a long-only option); descriptions further right
        if !inside || body.is_empty() || indent(line) > 6 {
            continue;
        }
        let (name, same_line) = match body.find("  ") {
            Some(p) => (&body[..p], !body[p..].trim().is_empty()),
            None => (body, false),
        };
        let below = lines
            .get(k + 1)
            .is_some_and(|n| indent(n) > 6 && !n.trim().is_empty());
        out.push((name.to_string(), same_line || below));
    }
    out
}

#[test]
fn every_option_and_command_is_described() {
    let mut todo: Vec<Vec<String>> = vec![Vec::new()];
    let mut seen = 0;
    let mut missing = Vec::new();
    while let Some(path) = todo.pop() {
        let text = help(&path);
        seen += 1;
        let entries = section(&text, "Options:")
            .into_iter()
            .chain(section(&text, "Arguments:"));
        for (name, described) in entries {
            if !described {
                missing.push(format!("hopfcert {} {name}", path.join(" ")));
            }
        }
        for (name, described) in section(&text, "Commands:") {
            if name == "help" {
                continue;
            }
            if !described {
                missing.push(format!("hopfcert {} {name} (command)", path.join(" ")));
            }
            let mut p = path.clone();
            p.push(name);
            todo.push(p);
        }
    }
    assert!(seen > 15, "only {seen} help pages");
    assert!(
        missing.is_empty(),
        "without a --help line:\n{}",
        missing.join("\n")
    );
}

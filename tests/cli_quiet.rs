//! `-q/--quiet` (issue 13 item 6): nothing on standard output but the machine output asked for
//! (`--json`, `-o -`); errors on standard error; the exit code carries the result.

mod common;

use common::{run, tmp};

#[test]
fn quiet_prints_only_what_was_asked_for() {
    let path = tmp("quiet.json");
    let p = path.to_str().unwrap();
    let (code, out, err) = run(&["-q", "certify", "all", "-o", p]);
    assert_eq!((code, out.as_str()), (0, ""), "{err}");
    assert!(std::fs::metadata(&path).unwrap().len() > 1000);
    let (code, out, _) = run(&["verify", "--quiet", p]);
    assert_eq!((code, out.as_str()), (0, ""));
    // machine output stays
    let (code, out, _) = run(&["certify", "all", "-q", "--json"]);
    assert_eq!(code, 0);
    assert!(serde_json::from_str::<serde_json::Value>(&out).is_ok());
    let (code, out, _) = run(&["-q", "certify", "all", "-o", "-"]);
    assert_eq!(code, 0);
    assert!(serde_json::from_str::<serde_json::Value>(&out).is_ok());
    // a failed verification is still exit 1, and bad input still says what on stderr
    let text = std::fs::read_to_string(&path).unwrap();
    let bad = tmp("quiet-bad.json");
    std::fs::write(&bad, text.replacen("\"n\": 1,", "\"n\": 7,", 1)).unwrap();
    let (code, out, _) = run(&["-q", "verify", bad.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (1, ""));
    let (code, out, err) = run(&["-q", "verify", "/nonexistent/c.json"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.contains("/nonexistent/c.json"), "{err}");
}

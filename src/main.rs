mod cli;

fn main() {
    // Behave like a Unix filter: writing to a closed pipe (`hopfcert … | head`) ends the process
    // quietly instead of panicking inside `println!`. Rust ignores SIGPIPE by default.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of one signal before any thread is started.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    std::process::exit(cli::main());
}

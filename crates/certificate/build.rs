//! Records the git revision this crate is built from (for certificates' provenance), when the
//! sources are a git checkout and git is installed; nothing otherwise.
fn main() {
    let git = std::path::Path::new("../../.git");
    if git.exists() {
        println!("cargo:rerun-if-changed=../../.git/HEAD");
        println!("cargo:rerun-if-changed=../../.git/refs");
        println!("cargo:rerun-if-changed=../../.git/packed-refs");
    }
    let rev = std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default();
    println!("cargo:rustc-env=HOPFCERT_GIT_REVISION={rev}");
}

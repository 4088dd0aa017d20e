//! `hopfcert model show`.

use super::*;

/// Runs `model show`; returns the exit code.
pub fn show(_args: ModelShowArgs) -> i32 {
    bad_input("this command is not implemented yet")
}

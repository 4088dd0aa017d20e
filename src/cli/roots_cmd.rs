//! `hopfcert certify roots` (rigorous root counts).

use super::*;

/// Runs `certify roots`; returns the exit code.
pub fn run(_args: RootsArgs) -> i32 {
    bad_input("`certify roots` is not implemented yet")
}

//! `hopfcert` subcommands of this family (owned by the stage they print).

use super::*;

/// Runs the command; returns the exit code.
pub fn run(_args: GroupCommand) -> i32 {
    bad_input("this command is not implemented yet")
}

//! `hopfcert certify critical|crossing|stability|all` (the spectral stage); `roots` is in `roots_cmd.rs`.

use super::*;

/// Runs a `certify` subcommand; returns the exit code.
pub fn run(cmd: CertifyCommand) -> i32 {
    match cmd {
        CertifyCommand::Critical(_a) => bad_input("`certify critical` is not implemented yet"),
        CertifyCommand::Crossing(_a) => bad_input("`certify crossing` is not implemented yet"),
        CertifyCommand::Stability(_a) => bad_input("`certify stability` is not implemented yet"),
        CertifyCommand::Roots(a) => roots_cmd::run(a),
        CertifyCommand::All(_a) => bad_input("`certify all` is not implemented yet"),
    }
}

//! The independent checker behind `hopfcert verify` (trusted base).
//!
//! Depends only on `interval`, `charfn`, `model` (and `groups` for degree claims) — never on the
//! code that found the answers (`spectrum`, `degree` search code).
pub mod roots;

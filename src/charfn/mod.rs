//! Characteristic functions: the term language (`terms`) and its evaluation.
pub mod terms;
pub use terms::{CharFn, Kernel, RatInterval, Term};

//! Characteristic functions: the term language (`terms`), its evaluation (`eval`) and the
//! builders of the contract's model kinds (`kinds`).
pub mod axis_series;
pub mod eval;
pub mod kinds;
pub mod terms;
pub use eval::{Compiled, DegreeInfo, Principal};
pub use terms::{CharFn, Kernel, RatInterval, Term};

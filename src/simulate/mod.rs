//! DDE integrator for the three memory kinds (see ARCHITECTURE.md).
//!
//! - [`series`]: Taylor-coefficient recurrences over an expression DAG, generic over the scalar.
//! - [`system`]: the model kinds and test equations compiled to expressions.
//! - [`history`]: initial histories and perturbations.
//! - [`taylor`]: the fast fixed-grid Taylor integrator (h = τ/p, jets in a ring buffer).
//! - [`output`], [`plot`]: CSV and SVG/PNG output.

pub mod adaptive;
pub mod affine;
pub mod experiment;
pub mod history;
pub mod output;
pub mod plot;
pub mod series;
pub mod system;
pub mod taylor;
pub mod verified;

pub use history::History;
pub use series::{Konst, Shape};
pub use system::{Dde, Kind, System};
pub use taylor::{integrate, sample, FastOptions, Trajectory};

/// Errors of the simulate stage; each message says what is wrong.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("invalid system: {0}")]
    BadSystem(String),
    #[error("invalid history: {0}")]
    BadHistory(String),
    #[error("invalid perturbation: {0}")]
    BadPerturb(String),
    #[error("invalid option: {0}")]
    BadOption(String),
    #[error("integration failed: {0}")]
    Failed(String),
}

//! hopfcert: certified symmetric Hopf bifurcation in delay-differential multi-agent systems.
//!
//! The pipeline, one module per stage (see ARCHITECTURE.md):
//! model → charfn → spectrum → groups → degree → certificate → verify; simulate beside it.

pub mod certificate;
pub mod charfn;
pub mod cli;
pub mod degree;
pub mod groups;
pub mod interval;
pub mod model;
pub mod simulate;
pub mod spectrum;
pub mod verify;

//! hopfcert: certified symmetric Hopf bifurcation for delay-differential multi-agent systems.
//!
//! This crate is the typed facade over the pipeline (see ARCHITECTURE.md); each stage is a crate
//! of its own, re-exported here under its stage name:
//! model → charfn → spectrum → groups → degree → certificate → verify; simulate beside it.
//! [`workflow`] holds the orchestration that joins stages (certify-all, the degree at a critical
//! point, experiments).

pub use hopfcert_certificate as certificate;
pub use hopfcert_charfn as charfn;
pub use hopfcert_degree as degree;
pub use hopfcert_groups as groups;
pub use hopfcert_interval as interval;
pub use hopfcert_model as model;
pub use hopfcert_simulate as simulate;
pub use hopfcert_spectrum as spectrum;
pub use hopfcert_verify as verify;

pub mod report;
pub mod workflow;

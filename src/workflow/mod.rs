//! Orchestration: workflows that join several stages of the pipeline.

pub mod at_point;
pub mod experiment;

//! spectrum stage (see ARCHITECTURE.md).
pub mod bounds;
pub mod roots;

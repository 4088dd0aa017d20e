//! spectrum stage (see ARCHITECTURE.md).

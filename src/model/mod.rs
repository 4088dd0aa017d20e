//! model stage (see ARCHITECTURE.md).

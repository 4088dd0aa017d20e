//! simulate stage (see ARCHITECTURE.md).

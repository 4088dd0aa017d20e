//! interval stage (see ARCHITECTURE.md).

//! degree stage (see ARCHITECTURE.md).

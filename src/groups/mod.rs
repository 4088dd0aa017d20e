//! groups stage (see ARCHITECTURE.md).

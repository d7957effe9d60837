//! The FMUs of this project (placeholder).

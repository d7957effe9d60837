//! The generic FMI 2.0 layer (placeholder).

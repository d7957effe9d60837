//! The impedance control device (placeholder).

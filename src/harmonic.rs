//! Harmonic fits (placeholder).

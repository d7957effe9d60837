//! The rotating elastic blade (placeholder until its module lands).

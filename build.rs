//! Link flags of the FMU binary.

fn main() {
    // Keep the library mapped after the importer's dlclose: Rust's runtime may still hold
    // thread-local destructors pointing into it (rust-lang/rust#91979; fmpy unloads FMUs).
    println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    println!("cargo:rerun-if-changed=build.rs");
}

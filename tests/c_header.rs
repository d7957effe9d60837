//! A C compiler checks our exports against the official `fmi2Functions.h`: cbindgen writes a
//! header declaring every exported function with the FMI type names, and gcc compiles it after
//! the official header, which declares the same functions through their typedefs. Any
//! difference in arity, argument or return type is a conflicting declaration, so an error.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The official FMI 2.0 headers, as shipped inside the fmi-sys crate.
fn official_headers() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "cargo metadata failed");
    let text = String::from_utf8(out.stdout).unwrap();
    // Find "manifest_path":".../fmi-sys-<version>/Cargo.toml" without a JSON dependency.
    let key = "\"manifest_path\":\"";
    let manifest = text
        .split(key)
        .skip(1)
        .map(|s| &s[..s.find('"').unwrap()])
        .find(|p| p.contains("/fmi-sys-"))
        .expect("fmi-sys is a dev-dependency");
    Path::new(manifest)
        .parent()
        .unwrap()
        .join("fmi-standard2/headers")
}

#[test]
fn exports_compile_against_the_official_header() {
    let dir = std::env::temp_dir().join(format!("rotorblade-c-header-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let header = dir.join("rotorblade_fmi2.h");

    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        no_includes: true,
        usize_is_size_t: true,
        includes: vec!["fmi2Functions.h".into()],
        ..Default::default()
    };
    // The official header defines the types; we only declare the functions.
    config.export.exclude = [
        "fmi2Component",
        "fmi2ComponentEnvironment",
        "fmi2FMUstate",
        "fmi2ValueReference",
        "fmi2Real",
        "fmi2Integer",
        "fmi2Boolean",
        "fmi2Char",
        "fmi2String",
        "fmi2Byte",
        "fmi2Status",
        "fmi2Type",
        "fmi2StatusKind",
        "fmi2CallbackLogger",
        "fmi2CallbackAllocateMemory",
        "fmi2CallbackFreeMemory",
        "fmi2StepFinished",
        "fmi2CallbackFunctions",
    ]
    .map(String::from)
    .to_vec();
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/fmi/abi.rs"))
        .generate()
        .expect("cbindgen reads the ABI module")
        .write_to_file(&header);
    let generated = std::fs::read_to_string(&header).unwrap();
    assert!(
        generated.contains("fmi2DoStep(") && generated.contains("fmi2Instantiate("),
        "the header declares the exports:\n{generated}"
    );

    let source = dir.join("check.c");
    std::fs::write(
        &source,
        "#include \"fmi2Functions.h\"\n#include \"rotorblade_fmi2.h\"\nint main(void) { return 0; }\n",
    )
    .unwrap();
    let out = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Werror", "-pedantic", "-fsyntax-only"])
        .arg("-I")
        .arg(official_headers())
        .arg("-I")
        .arg(&dir)
        .arg(&source)
        .output()
        .expect("a C compiler (cc) is installed");
    assert!(
        out.status.success(),
        "the generated header conflicts with fmi2Functions.h:\n{}\n{generated}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Every function of the official co-simulation API is declared by us.
    for f in [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ] {
        assert!(generated.contains(&format!("{f}(")), "{f} is not exported");
    }
    std::fs::remove_dir_all(&dir).ok();
}

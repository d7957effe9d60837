//! The C ABI as an importer sees it: the state machine, refusals and their log lines, FMU state,
//! and many instances on many threads. Calls go through the exported functions themselves.

use std::ffi::CString;
use std::sync::{Mutex, Once};

use rotorblade::fmi::Status;
use rotorblade::fmi::abi::{
    FMI2_CO_SIMULATION, FMI2_LAST_SUCCESSFUL_TIME, fmi2Byte, fmi2CallbackFunctions, fmi2Component,
    fmi2FMUstate, fmi2Status, fmi2Type,
};
use rotorblade::fmi::model::Model;
use rotorblade::fmi2_exports::*;
use rotorblade::models::impedance_device::{ImpedanceDevice, vr};

// ---- an importer's logger: fmi-sys's C handler formats the printf-style call and hands the text
// to the `log` crate, which we capture per instance name (tests run in parallel).

static LINES: Mutex<Vec<(String, log::Level, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        LINES
            .lock()
            .unwrap()
            .push((r.target().to_string(), r.level(), r.args().to_string()));
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

fn messages(instance: &str) -> Vec<String> {
    LINES
        .lock()
        .unwrap()
        .iter()
        .filter(|(t, _, _)| t == instance)
        .map(|(_, _, m)| m.clone())
        .collect()
}

fn callbacks() -> fmi2CallbackFunctions {
    static INIT: Once = Once::new();
    INIT.call_once(|| {
        log::set_logger(&CAPTURE).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
    });
    fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

fn guid() -> CString {
    guid_of("ImpedanceDevice")
}

fn guid_of(model_identifier: &str) -> CString {
    let m = rotorblade::models::all()
        .unwrap()
        .into_iter()
        .find(|m| m.model_identifier() == model_identifier)
        .unwrap();
    CString::new(m.guid).unwrap()
}

/// One instance, freed on drop.
struct Fmu {
    c: fmi2Component,
    name: String,
    _callbacks: Box<fmi2CallbackFunctions>,
}

const OK: fmi2Status = Status::Ok as fmi2Status;
const ERROR: fmi2Status = Status::Error as fmi2Status;

impl Fmu {
    fn new(name: &str) -> Fmu {
        Fmu::of(name, "ImpedanceDevice")
    }

    /// An instance of the model or variant `model_identifier`, by its GUID.
    fn of(name: &str, model_identifier: &str) -> Fmu {
        let callbacks = Box::new(callbacks());
        let n = CString::new(name).unwrap();
        let g = guid_of(model_identifier);
        // SAFETY: valid NUL-terminated strings and a callback table that outlives the instance.
        let c = unsafe {
            fmi2Instantiate(
                n.as_ptr(),
                FMI2_CO_SIMULATION,
                g.as_ptr(),
                c"file:///tmp".as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiation failed: {:?}", messages(name));
        Fmu {
            c,
            name: name.to_string(),
            _callbacks: callbacks,
        }
    }

    fn log(&self) -> Vec<String> {
        messages(&self.name)
    }

    // SAFETY (all methods): self.c is a live instance; arrays are Rust slices of the right length.
    fn setup(&self) -> fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) }
    }
    fn enter(&self) -> fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    fn exit(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    fn initialize(&self) {
        assert_eq!(
            (self.setup(), self.enter(), self.exit()),
            (OK, OK, OK),
            "{:?}",
            self.log()
        );
    }
    fn terminate(&self) -> fmi2Status {
        unsafe { fmi2Terminate(self.c) }
    }
    fn set_real(&self, vr: u32, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    fn set_integer(&self, vr: u32, v: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    fn get_integers(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![0; vrs.len()];
        let s = unsafe { fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    fn get_state(&self, state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2GetFMUstate(self.c, state) }
    }
    fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2SetFMUstate(self.c, state) }
    }
    fn free_state(&self, state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2FreeFMUstate(self.c, state) }
    }
    fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut n) },
            OK
        );
        let mut bytes = vec![0u8; n];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, n) },
            OK
        );
        bytes
    }
    fn deserialize(&self, bytes: &[u8], state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                state,
            )
        }
    }
    /// Steps `n` times by `h` from step number `first` (time `first * h`), returning the
    /// outputs after each step.
    fn run(&self, first: usize, h: f64, n: usize) -> Vec<Vec<f64>> {
        let outputs = [
            vr::SWASHPLATE_POSITION,
            vr::ACTUATOR_POSITION,
            vr::FRICTION_FORCE,
            vr::DISSIPATED_ENERGY,
        ];
        (0..n)
            .map(|i| {
                assert_eq!(self.step((first + i) as f64 * h, h), OK, "{:?}", self.log());
                self.get_reals(&outputs).1
            })
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: freed once, here.
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// The phases a test can bring an instance to.
#[derive(Clone, Copy, Debug)]
enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
}

fn at(phase: Phase, name: &str) -> Fmu {
    let f = Fmu::new(name);
    match phase {
        Phase::Instantiated => {}
        Phase::Initialization => {
            f.setup();
            f.enter();
        }
        Phase::StepComplete => f.initialize(),
        Phase::Terminated => {
            f.initialize();
            f.terminate();
        }
        Phase::Error => {
            f.initialize();
            assert_eq!(f.step(5.0, 0.1), ERROR); // wrong communication point
        }
    }
    f
}

#[derive(Clone, Copy, Debug)]
enum Call {
    Setup,
    Enter,
    Exit,
    Terminate,
    GetReal,
    SetInput,
    DoStep,
    CancelStep,
    GetRealStatus,
    GetOutputDerivatives,
}

fn invoke(f: &Fmu, call: Call) -> fmi2Status {
    let mut x = 0.0;
    let vr = vr::SWASHPLATE_POSITION;
    let order = 1;
    // SAFETY: live instance, one-element arrays.
    unsafe {
        match call {
            Call::Setup => f.setup(),
            Call::Enter => f.enter(),
            Call::Exit => f.exit(),
            Call::Terminate => f.terminate(),
            Call::GetReal => f.get_reals(&[vr]).0,
            Call::SetInput => f.set_real(vr::BASE_DISPLACEMENT, 0.0),
            Call::DoStep => f.step(0.0, 1e-3),
            Call::CancelStep => fmi2CancelStep(f.c),
            Call::GetRealStatus => fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut x),
            Call::GetOutputDerivatives => fmi2GetRealOutputDerivatives(f.c, &vr, 1, &order, &mut x),
        }
    }
}

#[test]
fn illegal_calls_are_refused_and_say_why() {
    use Call::*;
    // FMI 2.0.4 section 4.2.4, the co-simulation calling sequence table: calls NOT allowed in
    // each state (written out here from the specification, independent of our state table).
    let table: &[(Phase, &[Call])] = &[
        (
            Phase::Instantiated,
            &[
                Exit,
                Terminate,
                GetReal,
                DoStep,
                CancelStep,
                GetRealStatus,
                GetOutputDerivatives,
            ],
        ),
        (
            Phase::Initialization,
            &[
                Setup,
                Enter,
                Terminate,
                DoStep,
                CancelStep,
                GetRealStatus,
                GetOutputDerivatives,
            ],
        ),
        (Phase::StepComplete, &[Setup, Enter, Exit, CancelStep]),
        (
            Phase::Terminated,
            &[Setup, Enter, Exit, Terminate, SetInput, DoStep, CancelStep],
        ),
        (
            Phase::Error,
            &[
                Setup,
                Enter,
                Exit,
                Terminate,
                SetInput,
                DoStep,
                CancelStep,
                GetRealStatus,
            ],
        ),
    ];
    for (phase, calls) in table {
        for call in *calls {
            let name = format!("illegal-{phase:?}-{call:?}");
            let f = at(*phase, &name);
            assert_eq!(
                invoke(&f, *call),
                ERROR,
                "{call:?} in {phase:?} was accepted"
            );
            assert!(
                f.log()
                    .iter()
                    .any(|m| m.contains("is not allowed in state")),
                "{call:?} in {phase:?}: no log line says why: {:?}",
                f.log()
            );
        }
    }
}

#[test]
fn legal_calls_in_step_complete_are_accepted() {
    let f = at(Phase::StepComplete, "legal-step-complete");
    for call in [
        Call::GetReal,
        Call::SetInput,
        Call::DoStep,
        Call::GetRealStatus,
    ] {
        assert_eq!(invoke(&f, call), OK, "{call:?}: {:?}", f.log());
    }
    assert_eq!(f.terminate(), OK);
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    f.initialize(); // usable again after reset
}

#[test]
fn instantiating_twice_builds_the_model_registry_once() {
    let first = Fmu::of("registry-first", "ImpedanceDevice");
    let second = Fmu::of("registry-second", "RotorBlade");
    assert!(!first.c.is_null() && !second.c.is_null());
    // Other tests of this binary instantiate too, in parallel: still one build in all.
    assert_eq!(rotorblade::FMU_REGISTRY.builds(), 1);
}

#[test]
fn instantiate_checks_guid_type_and_name() {
    let callbacks = callbacks();
    let g = guid();
    let cases: [(&std::ffi::CStr, fmi2Type, &std::ffi::CStr, &str); 3] = [
        (
            c"bad-guid",
            FMI2_CO_SIMULATION,
            c"{00000000-0000-0000-0000-000000000000}",
            "matches no model",
        ),
        (c"bad-type", 0, g.as_c_str(), "co-simulation"),
        (c"", FMI2_CO_SIMULATION, g.as_c_str(), "instanceName"),
    ];
    for (name, ty, guid, why) in cases {
        // SAFETY: valid strings and callbacks.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                ty,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(c.is_null(), "{why}: instantiated");
        let log = LINES.lock().unwrap().clone();
        assert!(
            log.iter()
                .any(|(t, _, m)| t == name.to_str().unwrap() && m.contains(why)),
            "{why}: not in the log"
        );
    }
}

#[test]
fn bad_parameters_are_refused_naming_variable_and_range() {
    let cases: [(&str, u32, f64, &str); 4] = [
        ("neg-mass", vr::ACTUATING_MASS, -1.0, "[0.001, 100]"),
        ("nan-k1", vr::K1, f64::NAN, "finite"),
        ("zero-step", vr::SOLVER_STEP, 0.0, "[1e-7, 0.1]"),
        ("neg-step", vr::SOLVER_STEP, -1e-3, "[1e-7, 0.1]"),
    ];
    for (name, r, v, range) in cases {
        let f = Fmu::new(name);
        assert_eq!(f.set_real(r, v), ERROR, "{name} accepted");
        let var = &ImpedanceDevice::variables()[r as usize];
        assert!(
            f.log()
                .iter()
                .any(|m| m.contains(&var.name) && m.contains(range)),
            "{name}: {:?}",
            f.log()
        );
    }
    // A fixed parameter after initialization.
    let f = at(Phase::StepComplete, "fixed-after-init");
    assert_eq!(f.set_real(vr::K1, 1e5), ERROR);
    assert!(
        f.log()
            .iter()
            .any(|m| m.contains("device.k1 is a fixed parameter"))
    );
    // An enumeration out of range.
    let f = Fmu::new("bad-enum");
    assert_eq!(f.set_integer(vr::MODE, 7), ERROR);
    assert!(
        f.log()
            .iter()
            .any(|m| m.contains("device.mode") && m.contains("3 (switched)"))
    );
}

#[test]
fn percent_signs_reach_the_log_verbatim() {
    let f = Fmu::new("percent");
    let bogus = c"%s%n%x";
    let cats = [bogus.as_ptr()];
    // SAFETY: one valid category string.
    let s = unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) };
    assert_eq!(s, ERROR);
    assert!(
        f.log().iter().any(|m| m.contains("'%s%n%x'")),
        "{:?}",
        f.log()
    );
}

#[test]
fn fmu_state_restores_bit_for_bit_in_place_and_across_instances() {
    let f = at(Phase::StepComplete, "state-a");
    let h = 2.5e-3;
    f.run(0, h, 100);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(f.get_state(&mut s), OK);
    let first = f.run(100, h, 200);
    assert_eq!(f.set_state(s), OK);
    let again = f.run(100, h, 200);
    assert_eq!(first, again, "restore in place");

    // Serialize, restore into a fresh instance that has never run.
    let bytes = f.serialize(s);
    let g = Fmu::new("state-b");
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(g.deserialize(&bytes, &mut s2), OK, "{:?}", g.log());
    assert_eq!(g.set_state(s2), OK);
    assert_eq!(g.run(100, h, 200), first, "restore elsewhere");

    // Reusing a state slot overwrites it with the current state.
    assert_eq!(f.get_state(&mut s), OK);
    assert_eq!(f.serialize(s).len(), bytes.len());

    // Corrupted and truncated buffers are refused.
    let mut bad = bytes.clone();
    bad[bytes.len() / 2] ^= 0x10;
    let mut s3: fmi2FMUstate = std::ptr::null_mut();
    let h2 = Fmu::new("state-c");
    assert_eq!(h2.deserialize(&bad, &mut s3), ERROR);
    assert!(
        h2.log().iter().any(|m| m.contains("checksum")),
        "{:?}",
        h2.log()
    );
    let h3 = Fmu::new("state-d");
    assert_eq!(h3.deserialize(&bytes[..bytes.len() - 9], &mut s3), ERROR);
    assert!(s3.is_null());

    assert_eq!(f.free_state(&mut s), OK);
    assert!(s.is_null());
    assert_eq!(g.free_state(&mut s2), OK);
}

#[test]
fn instances_on_threads_stay_independent() {
    // Each instance has its own excitation frequency; interleaved on threads, each must give
    // exactly what it gives alone.
    let solo = |i: usize| {
        let f = Fmu::new(&format!("solo-{i}"));
        f.set_real(vr::EXCITATION_FREQUENCY, 10.0 + 7.0 * i as f64);
        f.initialize();
        f.run(0, 1e-3, 300)
    };
    let expected: Vec<_> = (0..4).map(solo).collect();
    let got: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4)
            .map(|i| {
                s.spawn(move || {
                    let f = Fmu::new(&format!("thread-{i}"));
                    f.set_real(vr::EXCITATION_FREQUENCY, 10.0 + 7.0 * i as f64);
                    f.initialize();
                    let mut out = Vec::new();
                    for k in 0..30 {
                        out.extend(f.run(k * 10, 1e-3, 10));
                        std::thread::yield_now();
                    }
                    out
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(got, expected);
}

#[test]
fn a_variant_is_instantiated_by_its_guid_and_behaves_as_its_base_model_so_set() {
    let entries = rotorblade::models::all().unwrap();
    let table = |id: &str| {
        entries
            .iter()
            .find(|m| m.description.info.model_identifier == id)
            .unwrap()
            .description
            .variables
            .clone()
    };
    let vars = table("RotorBladeArticulatedDevice");
    assert_eq!(vars.len(), table("RotorBlade").len());
    let vr_of = |name: &str| vars.iter().position(|v| v.name == name).unwrap() as u32;
    // (variable, the variant's item = 2 in each of these enumerations)
    let enums = [
        "hub.type",
        "device.pitch_link",
        "rotor.speed_mode",
        "initial.state",
    ]
    .map(vr_of);
    let variant = Fmu::of("variant", "RotorBladeArticulatedDevice");
    let base = Fmu::of("variant-base", "RotorBlade");
    // 100 rad/s, 0.05 rad collective held by a support spring under the swashplate (without
    // it, RotorBlade's default, the swashplate floats and the root pitch stays 0).
    let reals = [
        (vr_of("rotor.omega_input"), 100.0),
        (vr_of("control.collective"), 0.05),
        (vr_of("device.support_stiffness"), 2.75e5),
        // The variant's own default is the servos' 20 N s/m: the same in both.
        (vr_of("device.support_damping"), 0.0),
    ];
    let set_reals = |f: &Fmu| {
        for (r, v) in reals {
            assert_eq!(f.set_real(r, v), OK, "{:?}", f.log());
        }
    };
    // Values can be read from initialization mode on.
    for f in [&variant, &base] {
        set_reals(f);
        assert_eq!((f.setup(), f.enter()), (OK, OK), "{:?}", f.log());
    }
    let got = variant.get_integers(&enums);
    assert_eq!(got, (OK, vec![2, 2, 2, 2]), "{:?}", variant.log());
    assert_eq!(base.get_integers(&enums), (OK, vec![1, 1, 1, 1]));
    // The variant's presets survive fmi2Reset. SAFETY: live instance.
    assert_eq!(unsafe { fmi2Reset(variant.c) }, OK);
    set_reals(&variant);
    assert_eq!((variant.setup(), variant.enter()), (OK, OK));
    assert_eq!(variant.get_integers(&enums), (OK, vec![2, 2, 2, 2]));
    for &e in &enums {
        assert_eq!(base.set_integer(e, 2), OK, "{:?}", base.log());
    }
    let outputs: Vec<u32> = ["root.pitch", "tip.flap", "tip.lag", "pitch_link.force"]
        .map(vr_of)
        .to_vec();
    let mut runs = Vec::new();
    for f in [&variant, &base] {
        assert_eq!(f.exit(), OK, "{:?}", f.log());
        let h = 1e-3;
        let run: Vec<Vec<f64>> = (0..3)
            .map(|i| {
                assert_eq!(f.step(i as f64 * h, h), OK, "{:?}", f.log());
                f.get_reals(&outputs).1
            })
            .collect();
        runs.push(run);
    }
    assert!(runs[0][2][0] > 0.04, "root.pitch: {:?}", runs[0]);
    assert_eq!(
        runs[0], runs[1],
        "the variant differs from RotorBlade so set"
    );
}

/// libcosim's order: parameters set while instantiated, a get in initialization mode (which
/// builds the model early), then the inputs' initial values. The steady start must be the one at
/// those inputs, as when everything is set before the model is built.
#[test]
fn inputs_set_in_initialization_mode_after_a_get_are_used_for_the_start() {
    let entries = rotorblade::models::all().unwrap();
    let vars = &entries
        .iter()
        .find(|m| m.description.info.model_identifier == "RotorBladeArticulatedDevice")
        .unwrap()
        .description
        .variables;
    let vr_of = |name: &str| vars.iter().position(|v| v.name == name).unwrap() as u32;
    let parameter = (vr_of("device.support_stiffness"), 2.75e5);
    let inputs = [
        (vr_of("rotor.omega_input"), 100.0),
        (vr_of("control.collective"), 0.05),
    ];
    let outputs = ["rotor.omega", "root.pitch", "swashplate.position"].map(vr_of);
    let plain = Fmu::of("inputs-plain", "RotorBladeArticulatedDevice");
    for (r, v) in inputs.iter().chain([&parameter]) {
        assert_eq!(plain.set_real(*r, *v), OK);
    }
    plain.initialize();
    let late = Fmu::of("inputs-late", "RotorBladeArticulatedDevice");
    assert_eq!(late.set_real(parameter.0, parameter.1), OK);
    assert_eq!((late.setup(), late.enter()), (OK, OK));
    assert_eq!(
        late.get_reals(&outputs).1[0],
        0.0,
        "rotor.omega before the inputs"
    );
    for (r, v) in inputs {
        assert_eq!(late.set_real(r, v), OK);
    }
    assert_eq!(late.exit(), OK, "{:?}", late.log());
    for f in [&plain, &late] {
        assert_eq!(f.step(0.0, 1e-3), OK, "{:?}", f.log());
    }
    let (a, b) = (plain.get_reals(&outputs).1, late.get_reals(&outputs).1);
    assert_eq!(a[0], 100.0);
    assert_eq!(a, b, "the late inputs did not reach the start");
}

/// A state whose frame and checksum are valid is still checked for content (issue 12): a
/// non-finite or unreachable time, a stop time before the time, an Enumeration value that is
/// no item, a parameter out of its range.
#[test]
fn a_well_framed_state_with_bad_content_is_refused() {
    use rotorblade::fmi::serialization::{frame, unframe};
    let f = at(Phase::StepComplete, "content-a");
    f.run(0, 1e-3, 5);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(f.get_state(&mut s), OK);
    let bytes = f.serialize(s);
    let guid = guid().into_string().unwrap();
    let payload = unframe(&guid, &bytes).unwrap().to_vec();
    // Layout (instance.rs): u32 state, f64 time, f64 start, bool has_stop, f64 stop, u32 count,
    // then per variable a u32 tag and the value; device.mode (an Enumeration) is the first.
    let put_f64 =
        |p: &mut Vec<u8>, at: usize, v: f64| p[at..at + 8].copy_from_slice(&v.to_le_bytes());
    type Mutation = Box<dyn Fn(&mut Vec<u8>)>;
    let cases: Vec<(&str, Mutation)> = vec![
        ("time NaN", Box::new(move |p| put_f64(p, 4, f64::NAN))),
        ("time 1e300", Box::new(move |p| put_f64(p, 4, 1e300))),
        ("time before start", Box::new(move |p| put_f64(p, 4, -1.0))),
        (
            "stop before time",
            Box::new(move |p| {
                p[20] = 1;
                put_f64(p, 21, -0.5);
            }),
        ),
        (
            "mode 99",
            Box::new(|p| p[37..41].copy_from_slice(&99i32.to_le_bytes())),
        ),
        ("actuating mass 0", Box::new(move |p| put_f64(p, 45, 0.0))),
    ];
    for (k, (what, mutate)) in cases.iter().enumerate() {
        let mut p = payload.clone();
        mutate(&mut p);
        let g = Fmu::new(&format!("content-{k}"));
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(g.deserialize(&frame(&guid, &p), &mut s2), ERROR, "{what}");
        assert!(
            g.log()
                .iter()
                .any(|m| m.contains("serialized FMU state refused")),
            "{what}: {:?}",
            g.log()
        );
    }
    // The unchanged payload, framed again, is accepted.
    let g = Fmu::new("content-ok");
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        g.deserialize(&frame(&guid, &payload), &mut s2),
        OK,
        "{:?}",
        g.log()
    );
}

//! The variable table: every FMU variable declared once, in Rust.
//!
//! A model lists its variables as a `Vec<Variable>` whose value reference is its position in the
//! table. The table drives get/set dispatch, range checks, the model description and the
//! documentation. Only the causality/variability/initial combinations that FMI 2.0 allows
//! (specification section 2.2.7, table of combinations) can be declared: a [`Kind`] names one
//! legal combination, and the XML attributes are derived from it.

use std::fmt;

/// One legal FMI 2.0 combination of causality, variability and initial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// causality=parameter, variability=fixed, initial=exact: set before initialization only.
    FixedParameter,
    /// causality=parameter, variability=tunable, initial=exact: may also change between steps.
    TunableParameter,
    /// causality=calculatedParameter, variability=fixed, initial=calculated.
    CalculatedParameter,
    /// causality=input, continuous (Real) or discrete (Integer, Boolean, Enumeration); needs a start.
    Input,
    /// causality=output, continuous (Real) or discrete, initial=calculated.
    Output,
    /// causality=local, continuous or discrete, initial=calculated: visible for debugging.
    Local,
}

/// FMI 2.0 causality attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 initial attribute (absent for inputs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// The values of an enumeration type: `(name, description)`, numbered from 1.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    /// Type name in `TypeDefinitions`, e.g. `DeviceMode`.
    pub name: &'static str,
    pub items: &'static [(&'static str, &'static str)],
}

impl EnumType {
    /// The 1-based value of an item, by name.
    pub fn value_of(&self, item: &str) -> Option<i32> {
        self.items
            .iter()
            .position(|(n, _)| *n == item)
            .map(|i| i as i32 + 1)
    }

    /// The name of a 1-based value.
    pub fn name_of(&self, value: i32) -> Option<&'static str> {
        usize::try_from(value - 1)
            .ok()
            .and_then(|i| self.items.get(i))
            .map(|(n, _)| *n)
    }
}

/// The base type of a variable with its type-specific attributes.
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Real {
        /// Unit name, declared in `UnitDefinitions` (see [`units`]).
        unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
    },
    Integer {
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean,
    Enumeration(EnumType),
}

/// A start or current value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub kind: Kind,
    pub ty: VarType,
    /// Start value: required for parameters and inputs, absent for calculated variables
    /// (those start from a neutral value until the model computes them).
    pub start: Option<Value>,
    /// For outputs: the inputs (by value reference) this output depends on directly; empty
    /// when it depends on none (only on the internal state). Written as `dependencies` in
    /// ModelStructure, so every output states its dependencies explicitly.
    pub dependencies: Vec<u32>,
}

impl Variable {
    fn new(name: impl Into<String>, description: &str, kind: Kind, ty: VarType) -> Self {
        Variable {
            name: name.into(),
            description: description.to_string(),
            kind,
            ty,
            start: None,
            dependencies: Vec::new(),
        }
    }

    /// A Real variable with a unit (`""` for none).
    pub fn real(
        name: impl Into<String>,
        kind: Kind,
        unit: &'static str,
        description: &str,
    ) -> Self {
        let unit = (!unit.is_empty()).then_some(unit);
        Self::new(
            name,
            description,
            kind,
            VarType::Real {
                unit,
                min: None,
                max: None,
            },
        )
    }

    pub fn integer(name: impl Into<String>, kind: Kind, description: &str) -> Self {
        Self::new(
            name,
            description,
            kind,
            VarType::Integer {
                min: None,
                max: None,
            },
        )
    }

    pub fn boolean(name: impl Into<String>, kind: Kind, description: &str) -> Self {
        Self::new(name, description, kind, VarType::Boolean)
    }

    pub fn enumeration(
        name: impl Into<String>,
        kind: Kind,
        ty: &EnumType,
        description: &str,
    ) -> Self {
        Self::new(name, description, kind, VarType::Enumeration(ty.clone()))
    }

    /// Sets the start value (parameters and inputs).
    pub fn start(mut self, value: impl Into<Value>) -> Self {
        self.start = Some(value.into());
        self
    }

    /// Sets the allowed range of a Real or Integer (bounds included).
    pub fn range(mut self, lo: Option<f64>, hi: Option<f64>) -> Self {
        match &mut self.ty {
            VarType::Real { min, max, .. } => {
                *min = lo;
                *max = hi;
            }
            VarType::Integer { min, max } => {
                *min = lo.map(|v| v as i32);
                *max = hi.map(|v| v as i32);
            }
            _ => panic!("range() on a variable that is neither Real nor Integer"),
        }
        self
    }

    /// Output that depends directly on these inputs (FMI `dependencies`).
    pub fn depends_on(mut self, inputs: &[u32]) -> Self {
        self.dependencies = inputs.to_vec();
        self
    }

    pub fn causality(&self) -> Causality {
        match self.kind {
            Kind::FixedParameter | Kind::TunableParameter => Causality::Parameter,
            Kind::CalculatedParameter => Causality::CalculatedParameter,
            Kind::Input => Causality::Input,
            Kind::Output => Causality::Output,
            Kind::Local => Causality::Local,
        }
    }

    pub fn variability(&self) -> Variability {
        let discrete = !matches!(self.ty, VarType::Real { .. });
        match self.kind {
            Kind::FixedParameter | Kind::CalculatedParameter => Variability::Fixed,
            Kind::TunableParameter => Variability::Tunable,
            Kind::Input | Kind::Output | Kind::Local if discrete => Variability::Discrete,
            Kind::Input | Kind::Output | Kind::Local => Variability::Continuous,
        }
    }

    /// The `initial` attribute; inputs have none.
    pub fn initial(&self) -> Option<Initial> {
        match self.kind {
            Kind::FixedParameter | Kind::TunableParameter => Some(Initial::Exact),
            Kind::Input => None,
            Kind::CalculatedParameter | Kind::Output | Kind::Local => Some(Initial::Calculated),
        }
    }

    /// Whether an importer may set this variable in the given phase.
    pub fn settable(&self, phase: SetPhase) -> bool {
        matches!(
            (self.kind, phase),
            (
                Kind::FixedParameter | Kind::TunableParameter | Kind::Input,
                SetPhase::BeforeInit
            ) | (Kind::TunableParameter | Kind::Input, SetPhase::Stepping)
        )
    }

    /// A neutral value of this variable's type (for calculated variables before they are computed).
    pub fn zero(&self) -> Value {
        match self.ty {
            VarType::Real { .. } => Value::Real(0.0),
            VarType::Integer { .. } => Value::Integer(0),
            VarType::Boolean => Value::Boolean(false),
            VarType::Enumeration(_) => Value::Integer(1),
        }
    }

    /// Checks a value against this variable's type and range; the error names the variable and
    /// the allowed range, for the importer's log.
    pub fn check(&self, value: Value) -> Result<(), String> {
        match (&self.ty, value) {
            (VarType::Real { min, max, unit }, Value::Real(v)) => {
                let unit = unit.map(|u| format!(" {u}")).unwrap_or_default();
                if !v.is_finite() {
                    return Err(format!(
                        "{} = {v} is not a finite number; allowed: {}{unit}",
                        self.name,
                        range_text(*min, *max)
                    ));
                }
                if min.is_some_and(|m| v < m) || max.is_some_and(|m| v > m) {
                    return Err(format!(
                        "{} = {}{unit} is out of range; allowed: {}{unit}",
                        self.name,
                        number(v),
                        range_text(*min, *max)
                    ));
                }
                Ok(())
            }
            (VarType::Integer { min, max }, Value::Integer(v)) => {
                if min.is_some_and(|m| v < m) || max.is_some_and(|m| v > m) {
                    return Err(format!(
                        "{} = {v} is out of range; allowed: {}",
                        self.name,
                        range_text(min.map(f64::from), max.map(f64::from))
                    ));
                }
                Ok(())
            }
            (VarType::Enumeration(e), Value::Integer(v)) => {
                if e.name_of(v).is_none() {
                    let items: Vec<String> = e
                        .items
                        .iter()
                        .enumerate()
                        .map(|(i, (n, _))| format!("{} ({n})", i + 1))
                        .collect();
                    return Err(format!(
                        "{} = {v} is not a value of {}; allowed: {}",
                        self.name,
                        e.name,
                        items.join(", ")
                    ));
                }
                Ok(())
            }
            (VarType::Boolean, Value::Boolean(_)) => Ok(()),
            _ => Err(format!(
                "{} has another type than the value given",
                self.name
            )),
        }
    }
}

/// When a set call happens, for [`Variable::settable`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    /// Instantiated or initialization mode.
    BeforeInit,
    /// After initialization, between steps.
    Stepping,
}

/// A number as the description writes it: shortest round-trip form, exponent for very small
/// or large magnitudes.
pub fn number(x: f64) -> String {
    if x == 0.0 || (1e-3..1e7).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn range_text(min: Option<f64>, max: Option<f64>) -> String {
    match (min.map(number), max.map(number)) {
        (Some(a), Some(b)) => format!("[{a}, {b}]"),
        (Some(a), None) => format!(">= {a}"),
        (None, Some(b)) => format!("<= {b}"),
        (None, None) => "any finite value".to_string(),
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Real(v)
    }
}

impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::Integer(v)
    }
}

impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Boolean(v)
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v:?}"),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Boolean(v) => write!(f, "{v}"),
        }
    }
}

/// SI units the project uses, with their base-unit exponents for `UnitDefinitions`:
/// `(name, [kg, m, s, A, K, mol, cd, rad])`.
pub mod units {
    pub const ALL: &[(&str, [i32; 8])] = &[
        ("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
        ("m", [0, 1, 0, 0, 0, 0, 0, 0]),
        ("s", [0, 0, 1, 0, 0, 0, 0, 0]),
        ("Hz", [0, 0, -1, 0, 0, 0, 0, 0]),
        ("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
        ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
        ("N", [1, 1, -2, 0, 0, 0, 0, 0]),
        ("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
        ("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]),
        ("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
        ("N.m/m", [1, 1, -2, 0, 0, 0, 0, 0]),
        ("N.m2", [1, 3, -2, 0, 0, 0, 0, 0]),
        ("N.m3", [1, 4, -2, 0, 0, 0, 0, 0]),
        ("N.m4", [1, 5, -2, 0, 0, 0, 0, 0]),
        ("J", [1, 2, -2, 0, 0, 0, 0, 0]),
        ("W", [1, 2, -3, 0, 0, 0, 0, 0]),
        ("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]),
        ("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0]),
        ("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
        ("m2/s2", [0, 2, -2, 0, 0, 0, 0, 0]),
        ("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
        ("rad/m", [0, -1, 0, 0, 0, 0, 0, 1]),
        ("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]),
        ("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1]),
        ("1/rad", [0, 0, 0, 0, 0, 0, 0, -1]),
        ("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1]),
        ("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1]),
        ("N/m2", [1, -1, -2, 0, 0, 0, 0, 0]),
    ];

    pub fn is_known(unit: &str) -> bool {
        ALL.iter().any(|(n, _)| *n == unit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_map_to_the_legal_fmi2_combinations() {
        // FMI 2.0 section 2.2.7: the combinations below are marked legal (cases a-e of the table).
        let p = Variable::real("p", Kind::FixedParameter, "m", "").start(1.0);
        assert_eq!(
            (p.causality(), p.variability(), p.initial()),
            (
                Causality::Parameter,
                Variability::Fixed,
                Some(Initial::Exact)
            )
        );
        let i = Variable::boolean("i", Kind::Input, "").start(false);
        assert_eq!(
            (i.causality(), i.variability(), i.initial()),
            (Causality::Input, Variability::Discrete, None)
        );
        let o = Variable::real("o", Kind::Output, "m", "");
        assert_eq!(
            (o.causality(), o.variability(), o.initial()),
            (
                Causality::Output,
                Variability::Continuous,
                Some(Initial::Calculated)
            )
        );
        let c = Variable::real("c", Kind::CalculatedParameter, "Hz", "");
        assert_eq!(
            (c.causality(), c.variability(), c.initial()),
            (
                Causality::CalculatedParameter,
                Variability::Fixed,
                Some(Initial::Calculated)
            )
        );
    }

    #[test]
    fn range_errors_name_the_variable_and_the_range() {
        let v = Variable::real("device.k1", Kind::FixedParameter, "N/m", "")
            .start(1.0)
            .range(Some(0.0), None);
        let e = v.check(Value::Real(-2.0)).unwrap_err();
        assert!(e.contains("device.k1") && e.contains(">= 0"), "{e}");
        let e = v.check(Value::Real(f64::NAN)).unwrap_err();
        assert!(e.contains("device.k1") && e.contains("finite"), "{e}");
        assert!(v.check(Value::Real(3.0)).is_ok());
        // Large and small numbers in scientific notation, never 309 digits (issue 12).
        let w = Variable::real("blade.EA", Kind::FixedParameter, "N", "")
            .start(1.0)
            .range(Some(1.0), Some(1e12));
        let e = w.check(Value::Real(1e308)).unwrap_err();
        assert_eq!(
            e,
            "blade.EA = 1e308 N is out of range; allowed: [1, 1e12] N"
        );
        let e = w.check(Value::Real(1e-300)).unwrap_err();
        assert!(e.contains("= 1e-300 N"), "{e}");
    }

    #[test]
    fn enumeration_values_are_checked() {
        const MODES: EnumType = EnumType {
            name: "Mode",
            items: &[("a", ""), ("b", "")],
        };
        let v = Variable::enumeration("m", Kind::FixedParameter, &MODES, "").start(1);
        assert!(v.check(Value::Integer(2)).is_ok());
        let e = v.check(Value::Integer(3)).unwrap_err();
        assert!(e.contains("1 (a), 2 (b)"), "{e}");
        assert_eq!(MODES.value_of("b"), Some(2));
    }
}

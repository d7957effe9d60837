//! Scalars for the element routines: `f64` on the time-step hot path, and a forward-mode
//! dual number [`Dual`] that carries the derivatives with respect to the 16 element degrees
//! of freedom, so that tangent, mass, damping and stiffness matrices come out of the same
//! code as the residual, exactly (no finite differences, no hand-derived Jacobian to keep in step).

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// The arithmetic the element routines need.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + AddAssign
    + SubAssign
{
    /// A constant (zero derivative).
    fn cst(v: f64) -> Self;
    /// The value part.
    fn value(self) -> f64;
    /// `(sin, cos)`.
    fn sin_cos(self) -> (Self, Self);
}

impl Real for f64 {
    #[inline(always)]
    fn cst(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
}

/// A value and its derivatives with respect to `N` seeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    /// Value.
    pub v: f64,
    /// Derivatives.
    pub d: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// A value with derivative `slope` along seed `k`.
    pub fn seeded(v: f64, k: usize, slope: f64) -> Self {
        let mut d = [0.0; N];
        d[k] = slope;
        Self { v, d }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(mut self, o: Self) -> Self {
        self.v += o.v;
        for (a, b) in self.d.iter_mut().zip(o.d.iter()) {
            *a += *b;
        }
        self
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(mut self, o: Self) -> Self {
        self.v -= o.v;
        for (a, b) in self.d.iter_mut().zip(o.d.iter()) {
            *a -= *b;
        }
        self
    }
}

impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        let mut d = [0.0; N];
        for ((r, a), b) in d.iter_mut().zip(self.d.iter()).zip(o.d.iter()) {
            *r = a * o.v + b * self.v;
        }
        Self { v: self.v * o.v, d }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(mut self) -> Self {
        self.v = -self.v;
        for a in self.d.iter_mut() {
            *a = -*a;
        }
        self
    }
}

impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(mut self, o: f64) -> Self {
        self.v += o;
        self
    }
}

impl<const N: usize> Sub<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(mut self, o: f64) -> Self {
        self.v -= o;
        self
    }
}

impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(mut self, o: f64) -> Self {
        self.v *= o;
        for a in self.d.iter_mut() {
            *a *= o;
        }
        self
    }
}

impl<const N: usize> AddAssign for Dual<N> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<const N: usize> SubAssign for Dual<N> {
    #[inline(always)]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<const N: usize> Real for Dual<N> {
    #[inline(always)]
    fn cst(v: f64) -> Self {
        Self { v, d: [0.0; N] }
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self.v
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.v.sin_cos();
        let mut ds = [0.0; N];
        let mut dc = [0.0; N];
        for ((a, b), d) in ds.iter_mut().zip(dc.iter_mut()).zip(self.d.iter()) {
            *a = c * d;
            *b = -s * d;
        }
        (Self { v: s, d: ds }, Self { v: c, d: dc })
    }
}

/// A scalar that combines with scalars of type `F` (the frame's): `f64` with `f64`, a dual
/// number with `f64` (a hub whose motion is given) or with itself (hinges that move with the
/// unknowns).
pub trait Over<F>:
    Real + Mul<F, Output = Self> + Add<F, Output = Self> + Sub<F, Output = Self>
{
}

impl<T, F> Over<F> for T where T: Real + Mul<F, Output = T> + Add<F, Output = T> + Sub<F, Output = T>
{}

/// A 3-vector of any [`Real`]: positions (m), velocities (m/s), forces (N) and moments (N m)
/// alike, in `f64` or in dual numbers.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V3<T> {
    pub x: T,
    pub y: T,
    pub z: T,
}

impl<T: Real> V3<T> {
    #[inline(always)]
    pub fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }
    #[inline(always)]
    pub fn plus(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
    #[inline(always)]
    pub fn minus(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
    #[inline(always)]
    pub fn scale(self, k: f64) -> Self {
        Self::new(self.x * k, self.y * k, self.z * k)
    }
    #[inline(always)]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    /// `w x self` with a constant `w`.
    #[inline(always)]
    pub fn crossed_by(self, w: &V3<f64>) -> Self {
        Self::new(
            self.z * w.y - self.y * w.z,
            self.x * w.z - self.z * w.x,
            self.y * w.x - self.x * w.y,
        )
    }
    /// `w x self` with `w` of the frame's scalar.
    #[inline(always)]
    pub fn crossed_by_v<F: Real>(self, w: &V3<F>) -> Self
    where
        T: Over<F>,
    {
        Self::new(
            self.z * w.y - self.y * w.z,
            self.x * w.z - self.z * w.x,
            self.y * w.x - self.x * w.y,
        )
    }
    /// `self . o` with `o` of the frame's scalar.
    #[inline(always)]
    pub fn dot_v<F: Real>(self, o: &V3<F>) -> T
    where
        T: Over<F>,
    {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    /// `self - o` with `o` of the frame's scalar.
    #[inline(always)]
    pub fn minus_v<F: Real>(self, o: &V3<F>) -> Self
    where
        T: Over<F>,
    {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
    /// A constant vector: `a` in this scalar.
    #[inline(always)]
    pub fn constant(a: V3<f64>) -> Self {
        Self::new(T::cst(a.x), T::cst(a.y), T::cst(a.z))
    }
    /// The components `[x, y, z]`.
    #[inline(always)]
    pub fn to_array(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }
    /// `self x o`.
    #[inline(always)]
    pub fn cross(self, o: Self) -> Self {
        Self::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }
}

/// Serialized as the array `[x, y, z]` (the form the frame's motion had as arrays).
impl serde::Serialize for V3<f64> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.to_array().serialize(serializer)
    }
}

impl<'de> serde::Deserialize<'de> for V3<f64> {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let [x, y, z] = <[f64; 3]>::deserialize(deserializer)?;
        Ok(Self::new(x, y, z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dual_product_and_trig_rules() {
        // d/dx (x sin x) = sin x + x cos x, exact to rounding.
        let x = Dual::<2>::seeded(0.7, 0, 1.0);
        let (s, _) = x.sin_cos();
        let y = x * s;
        let exact = 0.7f64.sin() + 0.7 * 0.7f64.cos();
        assert!((y.d[0] - exact).abs() < 1e-15);
        assert_eq!(y.d[1], 0.0);
    }

    #[test]
    fn cross_product_by_constant() {
        let r = V3::new(1.0, 2.0, 3.0);
        let w = V3::new(0.0, 0.0, 2.0);
        let c = r.crossed_by(&w); // w x r = (-2*2, 2*1, 0)
        assert_eq!((c.x, c.y, c.z), (-4.0, 2.0, 0.0));
    }
}

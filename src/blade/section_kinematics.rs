//! The section at a point of an element (theory/structure.md §4, theory/kinematics.md §3): the
//! fields interpolated by the cubic Hermite shape functions and the deformed section's frame,
//! the axis point `r_c = (x + u, v, w)` and the section vectors
//! `e2 = (-(v' c + w' s), c, s)`, `e3 = (v' s - w' c, -s, c)` with their time derivatives,
//! generic over the scalar, shared by the element's forces, energies and point states.

use crate::numerics::dual::{Over, Real, V3};

/// The fields of an element's unknowns, in node order `[u, u', v, v', w, w', phi, phi']`:
/// extension.
pub const U: usize = 0;
/// Lag.
pub const V: usize = 1;
/// Flap.
pub const W: usize = 2;
/// Elastic twist.
pub const PHI: usize = 3;

/// Field `field` (or its derivative, by the shape functions `n` of that order) at a point of an
/// element with the 16 unknowns `q`.
#[inline(always)]
pub(crate) fn interp<T: Real>(q: &[T; 16], field: usize, n: &[f64; 4]) -> T {
    q[2 * field] * n[0]
        + q[2 * field + 1] * n[1]
        + q[8 + 2 * field] * n[2]
        + q[9 + 2 * field] * n[3]
}

/// The kinematics of the section at one point, shared by forces and energies.
pub(crate) struct SectionKinematics<T> {
    pub c: T,
    pub s: T,
    pub rc: V3<T>,
    pub rcd: V3<T>,
    pub e2: V3<T>,
    pub e3: V3<T>,
    pub ed2: V3<T>,
    pub ed3: V3<T>,
}

impl<T: Real> SectionKinematics<T> {
    /// Second time derivatives of the section vectors `e2`, `e3`, from the section's angular
    /// rate `p` and its derivative `pd`, and the slope rates and accelerations.
    #[inline(always)]
    pub fn second_derivatives(
        &self,
        p: T,
        pd: T,
        vd1: T,
        wd1: T,
        vdd1: T,
        wdd1: T,
    ) -> (V3<T>, V3<T>) {
        let (c, s) = (self.c, self.s);
        let pp = p * p;
        let edd2 = V3::new(
            -(vdd1 * c + wdd1 * s) + p * (vd1 * s - wd1 * c) + pd * self.e3.x + p * self.ed3.x,
            -(pd * s) - pp * c,
            pd * c - pp * s,
        );
        let edd3 = V3::new(
            vdd1 * s - wdd1 * c + p * (vd1 * c + wd1 * s) - pd * self.e2.x - p * self.ed2.x,
            pp * s - pd * c,
            -(pd * s) - pp * c,
        );
        (edd2, edd3)
    }
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn section_kinematics<T: Over<F>, F: Real>(
    x: f64,
    theta: F,
    theta_rate: F,
    u: T,
    v: T,
    w: T,
    v1: T,
    w1: T,
    phi: T,
    ud: T,
    vd: T,
    wd: T,
    vd1: T,
    wd1: T,
    phid: T,
) -> (SectionKinematics<T>, T) {
    let (s, c) = (phi + theta).sin_cos();
    let p = phid + theta_rate;
    let e2x = -(v1 * c + w1 * s);
    let e3x = v1 * s - w1 * c;
    let e2 = V3::new(e2x, c, s);
    let e3 = V3::new(e3x, -s, c);
    let ed2 = V3::new(-(vd1 * c + wd1 * s) + p * e3x, -(p * s), p * c);
    let ed3 = V3::new(vd1 * s - wd1 * c - p * e2x, -(p * c), -(p * s));
    (
        SectionKinematics {
            c,
            s,
            rc: V3::new(u + x, v, w),
            rcd: V3::new(ud, vd, wd),
            e2,
            e3,
            ed2,
            ed3,
        },
        p,
    )
}

//! Event location (`theory/device.md §4`): the event functions each contact state watches, all
//! affine in the augmented state, sampled at probe points and bracketed by a change of side or a
//! dip of their cubic Hermite interpolant, then located on the exact flow by the Illinois method.

use super::augmented::{
    Affine, Augmented, VC, relative_velocity_functional, stick_force_functional,
};
use super::contact::{Contact, EventKind, sign};
use super::exact_flow::{LazySegment, Segment};
use super::parameters::{DeviceMode, DeviceParameters};
use crate::numerics::hermite::interpolate_ends;

/// Events are located to this fraction of the internal step.
pub(super) const EVENT_TOLERANCE: f64 = 1e-12;

/// A probe point of a segment: `(tau, z, A z)`, the time into it (s), the state and its rate.
pub(super) type Probe = (f64, Augmented, Augmented);

/// An event function watched in a contact state; `sigma` fixes the side it starts on when known.
#[derive(Clone, Copy, Debug)]
pub(super) struct Watch {
    kind: EventKind,
    f: Affine,
    sigma: Option<f64>,
}

/// Event functions watched in a contact state.
pub(super) fn watches(p: &DeviceParameters, contact: Contact) -> [Option<Watch>; 2] {
    let switched = p.mode == DeviceMode::Switched;
    // An external swashplate's velocity is known at the updates, where the law sees it
    // ([`Device::set_swashplate`](super::Device::set_swashplate)); between them it is an extrapolation, whose zero
    // crossings (and the jumps back at the next update) would switch the contact for
    // nothing and hold it a dwell in the wrong state.
    let watch_controlled = switched && !p.external();
    let controlled = Watch {
        kind: EventKind::ControlledVelocityZero,
        f: Affine::unit(VC),
        sigma: None,
    };
    let relative = Watch {
        kind: EventKind::RelativeVelocityZero,
        f: relative_velocity_functional(),
        sigma: None,
    };
    match contact {
        Contact::Open if switched => [watch_controlled.then_some(controlled), Some(relative)],
        Contact::Open => [None, None],
        Contact::Slipping(direction) => [
            Some(Watch {
                sigma: Some(direction),
                ..relative
            }),
            watch_controlled.then_some(controlled),
        ],
        Contact::Sticking if p.friction_capacity.is_finite() => {
            let force = stick_force_functional(p);
            let limit = |s: f64| Watch {
                kind: EventKind::StickLimit,
                f: Affine {
                    c: force.c * -s,
                    d: p.friction_capacity,
                },
                sigma: Some(1.0),
            };
            [Some(limit(1.0)), Some(limit(-1.0))]
        }
        Contact::Sticking => [None, None],
    }
}

/// The earliest event in `(0, remaining]` of a segment (`probes[0..=count]` its probe points,
/// `segment` its exact flow, `tolerance` in s): the first probe interval over which a watched
/// function changes side, or where its cubic Hermite interpolant dips across and the exact flow
/// agrees, located by [`locate`].
pub(super) fn earliest(
    watches: [Option<Watch>; 2],
    probes: &[Probe],
    count: usize,
    segment: &mut LazySegment<'_>,
    tolerance: f64,
) -> Option<(f64, EventKind)> {
    let mut earliest: Option<(f64, EventKind)> = None;
    for watch in watches.into_iter().flatten() {
        let g = |i: usize| watch.f.eval(&probes[i].1);
        let d = |i: usize| watch.f.c.dot(&probes[i].2);
        let sigma = watch
            .sigma
            .unwrap_or_else(|| reference_sign(g(0), d(0), g(count)));
        if sigma == 0.0 {
            continue;
        }
        let tau = if sigma * g(0) < 0.0 {
            Some(0.0)
        } else {
            let mut bracket = None;
            for i in 0..count {
                let (lo, hi) = (probes[i].0, probes[i + 1].0);
                if earliest.is_some_and(|(t, _)| lo >= t) {
                    break;
                }
                if sigma * g(i + 1) < 0.0 {
                    bracket = Some((lo, hi));
                    break;
                }
                if let Some(dip) = hermite_dip(g(i), d(i), g(i + 1), d(i + 1), hi - lo, sigma) {
                    let seg = segment.get();
                    if sigma * seg.value(&watch.f, lo + dip) < 0.0 {
                        bracket = Some((lo, lo + dip));
                        break;
                    }
                }
            }
            bracket.map(|(lo, hi)| {
                let seg = segment.get();
                locate(seg, &watch.f, sigma, lo, hi, tolerance)
            })
        };
        if let Some(tau) = tau.filter(|&tau| earliest.is_none_or(|(t, _)| tau < t)) {
            earliest = Some((tau, watch.kind));
        }
    }
    earliest
}

/// The side an event function starts on: its sign, or if it starts at zero the sign it moves to.
fn reference_sign(g0: f64, d0: f64, g_end: f64) -> f64 {
    if g0 != 0.0 {
        sign(g0)
    } else if d0 != 0.0 {
        sign(d0)
    } else {
        sign(g_end)
    }
}

/// First interior point where the cubic Hermite interpolant of an event function (values `g0`, `g1`,
/// derivatives `d0`, `d1` over `length`) has crossed to the side `sigma g < 0`, if any.
fn hermite_dip(g0: f64, d0: f64, g1: f64, d1: f64, length: f64, sigma: f64) -> Option<f64> {
    const SAMPLES: usize = 16;
    (1..SAMPLES)
        .map(|j| j as f64 / SAMPLES as f64)
        .find_map(|u| {
            let (p, _) = interpolate_ends((g0, d0), (g1, d1), length, u);
            (sigma * p < 0.0).then_some(u * length)
        })
}

/// Illinois method on `[a, b]` with `sigma g(a) >= 0 > sigma g(b)`; returns the far end `b` of the
/// final bracket (where the function is already on the new side).
fn locate(
    segment: &Segment,
    f: &Affine,
    sigma: f64,
    mut a: f64,
    mut b: f64,
    tolerance: f64,
) -> f64 {
    let g = |tau: f64| sigma * segment.value(f, tau);
    let (mut ga, mut gb) = (g(a).max(0.0), g(b));
    let mut last_side = 0;
    for _ in 0..200 {
        if b - a <= tolerance {
            break;
        }
        let mut t = (a * gb - b * ga) / (gb - ga);
        if !(t > a && t < b) {
            t = 0.5 * (a + b);
        }
        let gt = g(t);
        if gt < 0.0 {
            b = t;
            gb = gt;
            if last_side == -1 {
                ga *= 0.5;
            }
            last_side = -1;
        } else {
            a = t;
            ga = gt;
            if last_side == 1 {
                gb *= 0.5;
            }
            last_side = 1;
        }
    }
    b
}

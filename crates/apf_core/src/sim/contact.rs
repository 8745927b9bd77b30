//! Contacts between control ticks. The run checks the gap at each tick, but between two ticks
//! the robot moves v·dt along its leg and a moving obstacle up to its speed times dt: when that
//! exceeds the bodies' size, a check at the ticks alone lets the robot pass through an obstacle
//! (or a fast obstacle pass through the robot) unseen. The gap between the robot's disc and an
//! obstacle's body changes at most as fast as the robot and the obstacle move together (the
//! distance to a translated core is 1-Lipschitz), so the interval can be cleared, or its first
//! contact found, by bisection with that bound.

use glam::DVec2;

use super::leg::Leg;
use crate::field::Field;

/// A gap above −this (metres) is not a contact between ticks: a nanometre's overlap, within what
/// the bisection resolves.
const GAP_TOLERANCE: f64 = 1e-9;

/// The contact time is resolved to this fraction of the interval.
const TIME_RESOLUTION: f64 = 1e-9;

/// The most gaps one obstacle's check of one interval evaluates. Only a robot that slides along
/// a body a hair's breadth from it for the whole interval needs more; the check then gives up
/// and the ticks decide.
const MAX_SAMPLES: usize = 4096;

/// The first contact of the robot with an obstacle during one control interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Contact {
    /// The obstacle touched.
    pub obstacle: usize,
    /// Seconds into the interval.
    pub after: f64,
    /// The gap then (negative).
    pub gap: f64,
}

/// The earliest contact during the interval of `duration` seconds from time `t` along `leg`
/// (which ends at `end`: the step's own end, bit for bit), between the robot's disc of `radius`
/// and the obstacles of `frozen` (`moving`'s obstacles where they are at `t`), each moving on
/// from there as in `moving`; `None` when every obstacle stays clear.
pub(super) fn first_contact(
    moving: &Field,
    frozen: &Field,
    radius: f64,
    (t, duration): (f64, f64),
    (leg, end): (&Leg, DVec2),
) -> Option<Contact> {
    let start = leg.start();
    frozen
        .obstacles()
        .iter()
        .enumerate()
        .filter_map(|(i, obstacle)| {
            let speed = leg.speed() + moving.obstacle_speed(i);
            // The obstacle's shift since t, 0 for a still one.
            let at_t = moving.obstacle_displacement(i, t);
            let shift = |s: f64| {
                if moving.obstacle_moves(i) {
                    moving.obstacle_displacement(i, t + s) - at_t
                } else {
                    DVec2::ZERO
                }
            };
            // A far body is cleared by its bounding circle alone.
            let reach = speed * duration;
            let clear_from = |p: DVec2, s: f64| obstacle.gap_below(p - shift(s), reach + radius);
            let g0 = clear_from(start, 0.0) - radius;
            let g1 = clear_from(end, duration) - radius;
            if g0 < 0.0 || (g0 + g1 - reach) / 2.0 >= -GAP_TOLERANCE {
                return None;
            }
            let gap = |s: f64| {
                let p = if s >= duration {
                    end
                } else {
                    leg.position_at(s)
                };
                obstacle.gap(p - shift(s)) - radius
            };
            // A contact is a gap below −GAP_TOLERANCE: the first zero of the gap shifted by it.
            let shifted = |s: f64| gap(s) + GAP_TOLERANCE;
            let ends = (g0 + GAP_TOLERANCE, g1 + GAP_TOLERANCE);
            earliest_below_zero(shifted, duration, ends, speed).map(|after| Contact {
                obstacle: i,
                after,
                gap: gap(after),
            })
        })
        .min_by(|a, b| {
            a.after
                .total_cmp(&b.after)
                .then(a.obstacle.cmp(&b.obstacle))
        })
}

/// The earliest time in (0, `duration`] where `gap` (≥ 0 at 0; `ends` its values at 0 and at
/// `duration`) is below 0, to [`TIME_RESOLUTION`] of `duration`, given that `gap` changes at
/// most `speed` per second; `None` when it stays at or above 0. The intervals are searched left
/// first, so the first one found to hold a negative gap is the earliest; one whose ends bound
/// the gap above 0 is cleared whole.
fn earliest_below_zero(
    gap: impl Fn(f64) -> f64,
    duration: f64,
    ends: (f64, f64),
    speed: f64,
) -> Option<f64> {
    let mut pending = vec![(0.0, duration, ends.0, ends.1)];
    let mut samples = 0;
    while let Some((a, b, ga, gb)) = pending.pop() {
        // The lowest the gap can reach on [a, b] from its values at the ends.
        if (ga + gb - speed * (b - a)) / 2.0 >= 0.0 {
            continue;
        }
        if b - a <= duration * TIME_RESOLUTION || samples >= MAX_SAMPLES {
            if gb < 0.0 {
                return Some(b);
            }
            continue;
        }
        let m = 0.5 * (a + b);
        let gm = gap(m);
        samples += 1;
        if gm < 0.0 {
            // The contact is at m or before: what lies after m no longer matters.
            pending.clear();
        } else {
            pending.push((m, b, gm, gb));
        }
        pending.push((a, m, ga, gm));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_earliest_dip_below_zero_is_found_and_a_near_miss_is_clear() {
        // Two dips, at 0.3 (to −0.01) and 0.7 (to −0.05): the first one counts.
        let gap = |s: f64| ((s - 0.3).abs() - 0.01).min((s - 0.7).abs() - 0.05) + 0.0;
        let found = earliest_below_zero(gap, 1.0, (gap(0.0), gap(1.0)), 1.0).expect("a contact");
        assert!((found - 0.29).abs() < 1e-8, "{found}");
        // A dip to +1e-6 is no contact, nor one that touches 0.
        for least in [1e-6, 0.0] {
            let near = |s: f64| (s - 0.5).abs() + least;
            assert_eq!(
                earliest_below_zero(near, 1.0, (near(0.0), near(1.0)), 1.0),
                None
            );
        }
    }
}

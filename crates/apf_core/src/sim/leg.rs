//! The robot's way through one control interval, as a function of the time into it: the arc of
//! the unicycle's constant (v, ω), or the point's straight line.

use glam::DVec2;

/// Where the robot goes during one control interval of constant command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Leg {
    /// The unicycle's arc from `start` at `heading` with speed `v` and turn rate `omega` (a
    /// straight line when ω·s is tiny).
    Arc {
        start: DVec2,
        heading: f64,
        v: f64,
        omega: f64,
    },
    /// The point's straight line from `start` at `velocity`, facing `heading` (kept when the
    /// point stands still).
    Line {
        start: DVec2,
        velocity: DVec2,
        heading: f64,
    },
}

impl Leg {
    /// The position `s` seconds into the interval.
    pub(super) fn position_at(&self, s: f64) -> DVec2 {
        match *self {
            Self::Arc {
                start,
                heading,
                v,
                omega,
            } => start + arc_displacement(heading, v, omega, s),
            Self::Line {
                start, velocity, ..
            } => start + velocity * s,
        }
    }

    /// Where the leg starts.
    pub(super) fn start(&self) -> DVec2 {
        match *self {
            Self::Arc { start, .. } | Self::Line { start, .. } => start,
        }
    }

    /// The heading `s` seconds into the interval (unwrapped).
    pub(super) fn heading_at(&self, s: f64) -> f64 {
        match *self {
            Self::Arc { heading, omega, .. } => heading + omega * s,
            Self::Line { heading, .. } => heading,
        }
    }

    /// The robot's speed along the leg, in m/s.
    pub(super) fn speed(&self) -> f64 {
        match *self {
            Self::Arc { v, .. } => v.abs(),
            Self::Line { velocity, .. } => velocity.length(),
        }
    }
}

/// The displacement along the arc of constant speed `v` and turn rate `omega` from `heading`
/// after `s` seconds: exact, with a second-order series for tiny turns (avoiding 0/0).
pub(super) fn arc_displacement(heading: f64, v: f64, omega: f64, s: f64) -> DVec2 {
    let turn = omega * s;
    let (sin0, cos0) = heading.sin_cos();
    if turn.abs() > 1e-9 {
        let (sin1, cos1) = (heading + turn).sin_cos();
        v / omega * DVec2::new(sin1 - sin0, cos0 - cos1)
    } else {
        v * s * DVec2::new(cos0 - 0.5 * turn * sin0, sin0 + 0.5 * turn * cos0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_arc_keeps_its_speed_and_turns_at_its_rate() {
        let leg = Leg::Arc {
            start: DVec2::new(1.0, -0.5),
            heading: 0.7,
            v: 0.3,
            omega: 2.0,
        };
        assert_eq!(leg.position_at(0.0), DVec2::new(1.0, -0.5));
        // The chord of a short piece is its length v·h, in the direction of the heading then.
        let (s, h) = (0.4, 1e-6);
        let chord = leg.position_at(s + h) - leg.position_at(s - h);
        assert!((chord.length() / (2.0 * h) - 0.3).abs() < 1e-6);
        let direction = leg.heading_at(s);
        assert!((chord.y.atan2(chord.x) - direction).abs() < 1e-6);
        assert!((direction - (0.7 + 0.8)).abs() < 1e-15);
        assert_eq!(leg.speed(), 0.3);
    }
}

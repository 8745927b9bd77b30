//! Limited, noisy sensing: what the robot knows of the obstacles at a control tick.
//!
//! Without `robot.sensing_range` and `robot.sensor_noise` the robot knows every obstacle exactly,
//! as in the paper. With a range, an obstacle (and the attractors attached to it) acts on the
//! robot only while its body is within the range; with noise, each sensed obstacle is seen
//! displaced by a Gaussian error drawn afresh at each tick from a generator seeded by
//! `robot.seed`, so that a noisy run is reproducible bit for bit on one platform.

use glam::DVec2;

use crate::field::Field;
use crate::scene::Robot;

/// Whether the robot senses each obstacle of `field` (the field at the tick) from `position`:
/// its body within `robot.sensing_range` (every obstacle without a range).
pub fn sensed_obstacles(field: &Field, robot: &Robot, position: DVec2) -> Vec<bool> {
    field
        .obstacles()
        .iter()
        .map(|o| {
            robot
                .sensing_range
                .is_none_or(|range| o.gap(position) <= range)
        })
        .collect()
}

/// Whether `robot` senses less than everything exactly.
pub fn is_limited(robot: &Robot) -> bool {
    robot.sensing_range.is_some() || robot.sensor_noise > 0.0
}

/// The robot's sensors: the noise generator, advanced one draw per obstacle and axis per tick.
#[derive(Clone, Debug)]
pub struct Sensors {
    state: u64,
    /// A second normal deviate left over from the last Box–Muller pair.
    spare: Option<f64>,
}

impl Sensors {
    /// Sensors seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            state: seed,
            spare: None,
        }
    }

    /// Fills `shifts` with what the robot senses from `position` of each obstacle of `truth`
    /// (the true field at the tick): `None` for an obstacle out of range, else `moved[i]` (how
    /// far it has moved from where the scene places it, zero when missing) plus its sensing
    /// error. Draws two deviates per obstacle, sensed or not,
    /// so that the errors of one obstacle do not depend on which others are in range.
    pub fn sense_into(
        &mut self,
        truth: &Field,
        robot: &Robot,
        position: DVec2,
        moved: &[DVec2],
        shifts: &mut Vec<Option<DVec2>>,
    ) {
        let sigma = robot.sensor_noise;
        shifts.clear();
        for (i, o) in truth.obstacles().iter().enumerate() {
            let error = if sigma > 0.0 {
                sigma * DVec2::new(self.normal(), self.normal())
            } else {
                DVec2::ZERO
            };
            let sensed = robot
                .sensing_range
                .is_none_or(|range| o.gap_at_least(position) <= range && o.gap(position) <= range);
            let d = moved.get(i).copied().unwrap_or(DVec2::ZERO);
            shifts.push(sensed.then_some(d + error));
        }
    }

    /// The next uniform deviate in (0, 1), from SplitMix64 (Steele, Lea and Flood 2014).
    fn uniform(&mut self) -> f64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // The top 53 bits, offset by half a step so that 0 never comes out.
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// The next standard normal deviate (Box–Muller).
    fn normal(&mut self) -> f64 {
        if let Some(spare) = self.spare.take() {
            return spare;
        }
        let (u, v) = (self.uniform(), self.uniform());
        let r = (-2.0 * u.ln()).sqrt();
        let angle = std::f64::consts::TAU * v;
        self.spare = Some(r * angle.sin());
        r * angle.cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_noise_is_seeded_and_standard_normal() {
        let draws = |seed| {
            let mut sensors = Sensors::new(seed);
            (0..20_000).map(|_| sensors.normal()).collect::<Vec<f64>>()
        };
        assert_eq!(draws(7), draws(7));
        assert_ne!(draws(7), draws(8));
        let x = draws(3);
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let variance = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((variance - 1.0).abs() < 0.04, "variance {variance}");
    }
}

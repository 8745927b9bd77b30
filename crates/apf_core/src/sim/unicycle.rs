//! The differential-drive robot with gradient tracking, eqs. (22)–(24).

use glam::DVec2;

use super::leg::Leg;
use super::{Step, wrap_angle};
use crate::field::Field;
use crate::scene::Robot;

/// One control interval: ω = Kφ with φ the wrapped angle from the heading to −∇U_t (eqs. 22–23),
/// the given speed `v` (eq. 24), and the unicycle kinematics integrated exactly over `dt` for the
/// constant (v, ω): an arc of a circle, or a straight line when ω = 0.
pub(super) fn step(
    field: &Field,
    robot: &Robot,
    position: DVec2,
    heading: f64,
    v: f64,
    dt: f64,
) -> Step {
    let desired = -field.gradient(position);
    let heading_error = if desired.length_squared() > 0.0 {
        wrap_angle(desired.y.atan2(desired.x) - heading)
    } else {
        0.0
    };
    let omega = robot.heading_gain * heading_error;
    let leg = Leg::Arc {
        start: position,
        heading,
        v,
        omega,
    };
    Step {
        v,
        omega,
        heading_error,
        position: leg.position_at(dt),
        heading: wrap_angle(heading + omega * dt),
        leg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;

    #[test]
    fn exact_arc_matches_fine_euler_integration() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let robot = Robot {
            heading_gain: 5.0,
            ..Robot::default()
        };
        let p0 = DVec2::new(0.0, 0.05);
        let heading = 1.0;
        let exact = step(&field, &robot, p0, heading, 0.1, 1.0 / 30.0);
        // Euler with 10⁵ sub-steps of the same constant (v, ω).
        let n = 100_000;
        let h = 1.0 / 30.0 / n as f64;
        let (mut p, mut th) = (p0, heading);
        for _ in 0..n {
            p += 0.1 * h * DVec2::new(th.cos(), th.sin());
            th += exact.omega * h;
        }
        assert!(
            p.distance(exact.position) < 1e-7,
            "{p} vs {}",
            exact.position
        );
        assert!((wrap_angle(th) - exact.heading).abs() < 1e-9);
    }
}

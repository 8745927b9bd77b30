//! A simulation under way, advanced a bounded number of control ticks at a time, so that a long
//! run can be spread over the frames of an interactive viewer. [`super::simulate`] is a run
//! advanced to its end; both give the same ticks, bit for bit.

use glam::DVec2;

use super::{Model, Outcome, ProgressMonitor, Simulation, Tick, point, speed_law, unicycle};
use super::{Sensors, contact, is_limited, start_heading, wrap_angle};
use crate::field::Field;
use crate::scene::Robot;

/// The most control ticks one run may integrate, whatever `max_time × control_rate` says.
const MAX_TICKS: f64 = 1e7;

/// A simulation of one model on one field, from the start until it reaches the goal, gets stuck,
/// collides or runs out of time. [`Run::simulation`] is the run so far: while it is under way
/// its outcome is [`Outcome::Running`] and its time, position and length are those reached.
#[derive(Clone, Debug)]
pub struct Run {
    robot: Robot,
    dt: f64,
    max_ticks: usize,
    heading: f64,
    /// The fastest any obstacle moves, in m/s (0 in a still scene).
    fastest_obstacle: f64,
    monitor: ProgressMonitor,
    sensors: Sensors,
    /// The field at the last tick, updated in place (with moving obstacles).
    truth: Option<Field>,
    /// The field the robot sensed at the last tick, updated in place (with limited sensing).
    sensed: Option<Field>,
    /// Each obstacle's displacement at the last tick, and what the robot sensed of it.
    displacements: Vec<DVec2>,
    shifts: Vec<Option<DVec2>>,
    simulation: Simulation,
}

impl Run {
    /// A run of `model` on `field` for `robot`, at its start; nothing is integrated yet.
    pub fn new(field: &Field, robot: &Robot, model: Model) -> Self {
        let dt = 1.0 / robot.control_rate;
        let max_ticks = (robot.max_time * robot.control_rate)
            .ceil()
            .clamp(0.0, MAX_TICKS) as usize;
        Self {
            robot: robot.clone(),
            dt,
            max_ticks,
            heading: wrap_angle(start_heading(field, robot)),
            fastest_obstacle: (0..field.obstacles().len())
                .map(|i| field.obstacle_speed(i))
                .fold(0.0, f64::max),
            monitor: ProgressMonitor::new(field.value(robot.start)),
            sensors: Sensors::new(robot.seed),
            truth: None,
            sensed: None,
            displacements: Vec::new(),
            shifts: Vec::new(),
            simulation: Simulation {
                model,
                outcome: Outcome::Running,
                time: 0.0,
                final_position: robot.start,
                path_length: 0.0,
                min_clearance: None,
                steps: 0,
                closest_approaches: Vec::new(),
                ticks: Vec::with_capacity(max_ticks.min(20_000) + 1),
            },
        }
    }

    /// The run so far (all of it once [`Run::is_finished`]).
    pub fn simulation(&self) -> &Simulation {
        &self.simulation
    }

    /// The finished simulation, or the run so far.
    pub fn into_simulation(self) -> Simulation {
        self.simulation
    }

    /// Whether the run has ended.
    pub fn is_finished(&self) -> bool {
        self.simulation.outcome != Outcome::Running
    }

    /// The term evaluations (see [`Field::value_counting`]) one control tick costs on `field`
    /// (about three evaluations of every term: the gradient, the potential and the clearance).
    pub fn work_per_tick(field: &Field) -> u64 {
        3 * (field.term_cost() as u64 + 1)
    }

    /// Integrates at most `ticks` more control ticks on `field` (the field the run was made
    /// for). Returns whether the run has ended.
    pub fn advance(&mut self, field: &Field, ticks: usize) -> bool {
        for _ in 0..ticks {
            if self.is_finished() {
                break;
            }
            if let Some(outcome) = self.tick(field) {
                self.simulation.outcome = outcome;
            }
        }
        self.is_finished()
    }

    /// One control tick on `field` (frozen at the tick's time when obstacles move, and as the
    /// robot senses it when its sensing is limited); the outcome when the run ends at it.
    fn tick(&mut self, field: &Field) -> Option<Outcome> {
        let t = self.simulation.steps as f64 * self.dt;
        let dynamic = field.is_dynamic();
        if !dynamic && !is_limited(&self.robot) {
            return self.tick_on(field, field, field, t);
        }
        // The fields of this tick, updated in place: the truth (obstacles where they are at t)
        // and what the robot senses of it.
        let mut truth = self.truth.take().unwrap_or_else(|| field.clone());
        self.displacements.clear();
        self.displacements
            .extend((0..field.obstacles().len()).map(|i| field.obstacle_displacement(i, t)));
        if dynamic {
            self.shifts.clear();
            self.shifts
                .extend(self.displacements.iter().map(|d| Some(*d)));
            field.moved_into(&self.shifts, &mut truth);
            self.record_approaches(field, &truth, t);
        }
        let outcome = if is_limited(&self.robot) {
            let mut sensed = self.sensed.take().unwrap_or_else(|| field.clone());
            let position = self.simulation.final_position;
            let mut shifts = std::mem::take(&mut self.shifts);
            self.sensors.sense_into(
                &truth,
                &self.robot,
                position,
                &self.displacements,
                &mut shifts,
            );
            field.moved_into(&shifts, &mut sensed);
            self.shifts = shifts;
            let outcome = self.tick_on(field, &truth, &sensed, t);
            self.sensed = Some(sensed);
            outcome
        } else {
            self.tick_on(field, &truth, &truth, t)
        };
        self.truth = Some(truth);
        outcome
    }

    /// Keeps, for each moving obstacle of `field`, the tick where the robot is nearest its body
    /// in `frozen` (the field at time `t`).
    fn record_approaches(&mut self, field: &Field, frozen: &Field, t: f64) {
        let position = self.simulation.final_position;
        let approaches = &mut self.simulation.closest_approaches;
        let moving = (0..field.obstacles().len()).filter(|&i| field.obstacle_moves(i));
        for (slot, i) in moving.enumerate() {
            let best = approaches.get(slot).map_or(f64::INFINITY, |a| a.gap);
            let gap = frozen.obstacles()[i].gap_below(position, best + self.robot.radius)
                - self.robot.radius;
            let approach = super::ClosestApproach {
                obstacle: i,
                time: t,
                robot: position,
                obstacle_position: field.obstacle_position(i, t),
                gap,
            };
            match approaches.get_mut(slot) {
                Some(best) if best.gap <= gap => {}
                Some(best) => *best = approach,
                None => approaches.push(approach),
            }
        }
    }

    /// Makes a contact with a moving obstacle between ticks its closest approach.
    fn note_contact(&mut self, moving: &Field, contact: contact::Contact) {
        let run = &mut self.simulation;
        let slot = (0..contact.obstacle)
            .filter(|&i| moving.obstacle_moves(i))
            .count();
        if let Some(best) = run
            .closest_approaches
            .get_mut(slot)
            .filter(|_| moving.obstacle_moves(contact.obstacle))
        {
            *best = super::ClosestApproach {
                obstacle: contact.obstacle,
                time: run.time,
                robot: run.final_position,
                obstacle_position: moving.obstacle_position(contact.obstacle, run.time),
                gap: contact.gap,
            };
        }
    }

    /// One control tick at time `t`: collisions, arrival and progress on the still field `field`
    /// (`moving` frozen at `t`), the command from the field the robot senses, `control`, and the
    /// check for a contact before the next tick, with the obstacles moving on as in `moving`.
    fn tick_on(
        &mut self,
        moving: &Field,
        field: &Field,
        control: &Field,
        t: f64,
    ) -> Option<Outcome> {
        let robot = &self.robot;
        let run = &mut self.simulation;
        let position = run.final_position;
        let heading = self.heading;
        // The nearest body; a far polygon is passed over by its bounding circle.
        let gap = field
            .obstacles()
            .iter()
            .fold(None, |nearest: Option<f64>, o| {
                let limit = nearest.map_or(f64::INFINITY, |g| g + robot.radius);
                let gap = o.gap_below(position, limit) - robot.radius;
                Some(nearest.map_or(gap, |g| g.min(gap)))
            });
        if let Some(gap) = gap {
            run.min_clearance = Some(run.min_clearance.map_or(gap, |m: f64| m.min(gap)));
        }
        let distance = position.distance(field.goal());
        let stop = if gap.is_some_and(|g| g < 0.0) {
            Some(Outcome::Collision)
        } else if distance <= robot.goal_tolerance {
            Some(Outcome::Reached)
        } else if run.steps >= self.max_ticks {
            Some(Outcome::Timeout)
        } else if self.monitor.is_stuck(t, distance, field.value(position)) {
            Some(Outcome::Stuck)
        } else {
            None
        };
        if let Some(outcome) = stop {
            run.ticks.push(Tick {
                t,
                position,
                heading,
                v: 0.0,
                omega: 0.0,
                heading_error: 0.0,
            });
            return Some(outcome);
        }
        let v = speed_law(robot, t, distance);
        let step = match run.model {
            Model::Unicycle => unicycle::step(control, robot, position, heading, v, self.dt),
            Model::Point => point::step(control, position, heading, v, self.dt),
        };
        run.ticks.push(Tick {
            t,
            position,
            heading,
            v: step.v,
            omega: step.omega,
            heading_error: step.heading_error,
        });
        if !(step.position.is_finite() && step.heading.is_finite()) {
            // Unreachable for a validated field; stop rather than propagate NaN.
            return Some(Outcome::Stuck);
        }
        // Every gap can shrink by at most (v + the fastest obstacle's speed)·dt before the next
        // tick: only a nearer body needs the check between ticks.
        let reach = (step.v.abs() + self.fastest_obstacle) * self.dt;
        let contact = gap.filter(|&g| g < reach).and_then(|_| {
            let leg = (&step.leg, step.position);
            contact::first_contact(moving, field, robot.radius, (t, self.dt), leg)
        });
        if let Some(contact) = contact {
            // The robot touched a body before the next tick: the run ends there.
            let touch = step.leg.position_at(contact.after);
            run.path_length += touch.distance(position);
            run.final_position = touch;
            run.steps += 1;
            run.time = t + contact.after;
            run.min_clearance = Some(
                run.min_clearance
                    .map_or(contact.gap, |m| m.min(contact.gap)),
            );
            self.heading = wrap_angle(step.leg.heading_at(contact.after));
            run.ticks.push(Tick {
                t: run.time,
                position: touch,
                heading: self.heading,
                v: 0.0,
                omega: 0.0,
                heading_error: 0.0,
            });
            self.note_contact(moving, contact);
            return Some(Outcome::Collision);
        }
        run.path_length += step.position.distance(position);
        run.final_position = step.position;
        self.heading = step.heading;
        run.steps += 1;
        run.time = run.steps as f64 * self.dt;
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;
    use crate::sim::simulate;

    #[test]
    fn a_run_advanced_in_slices_is_the_simulation_bit_for_bit() {
        for name in ["paper-test1", "paper-test2", "paper-fig2b-local-minimum"] {
            let preset = crate::presets::PRESETS
                .iter()
                .find(|p| p.name == name)
                .expect("preset");
            let scene = Scene::from_json(preset.json).expect("valid");
            let field = Field::new(&scene).expect("valid");
            for model in [Model::Unicycle, Model::Point] {
                let whole = simulate(&field, &scene.robot, model);
                let mut run = Run::new(&field, &scene.robot, model);
                let mut slices = 0;
                while !run.advance(&field, 7) {
                    slices += 1;
                    let so_far = run.simulation();
                    assert_eq!(so_far.outcome, Outcome::Running);
                    assert_eq!(so_far.steps, 7 * slices);
                    assert_eq!(so_far.ticks.len(), so_far.steps);
                    assert_eq!(
                        so_far.time,
                        so_far.steps as f64 * (1.0 / scene.robot.control_rate)
                    );
                }
                assert!(slices > 10, "{name}: {slices}");
                assert_eq!(run.into_simulation(), whole, "{name} {model:?}");
                assert_ne!(whole.outcome, Outcome::Running);
            }
        }
    }
}

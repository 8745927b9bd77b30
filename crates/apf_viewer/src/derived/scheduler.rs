//! One frame budget for every incremental job (the numeric onsets, the bifurcation diagram, the
//! sweep): each frame the jobs take turns, one step each, until the budget is spent. The job that
//! starts rotates, so none starves when one step fills the budget.

/// Work that is done one bounded step at a time.
pub trait Job {
    /// Its name, for the status bar.
    fn name(&self) -> &'static str;
    /// Whether steps remain.
    fn has_work(&self) -> bool;
    /// Whether it may run while the user drags something (else it waits for rest).
    fn runs_while_interacting(&self) -> bool;
    /// Runs one step.
    fn step(&mut self);
}

/// The turn order across frames.
#[derive(Clone, Debug, Default)]
pub struct Scheduler {
    first: usize,
}

/// What one frame's turn did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Turn {
    /// The steps run.
    pub steps: usize,
    /// Whether work remains that may run now (so another frame should follow).
    pub work_left: bool,
}

impl Scheduler {
    /// Runs steps of `jobs` in turn while `time_left()` says so (at least one step when any job
    /// has work). Jobs that do not run while interacting wait when `interacting`.
    pub fn run(
        &mut self,
        jobs: &mut [&mut dyn Job],
        interacting: bool,
        mut time_left: impl FnMut() -> bool,
    ) -> Turn {
        let mut turn = Turn::default();
        let count = jobs.len();
        if count == 0 {
            return turn;
        }
        let runnable =
            |job: &dyn Job| job.has_work() && (!interacting || job.runs_while_interacting());
        let start = self.first % count;
        self.first = (start + 1) % count;
        'frame: loop {
            let mut ran = false;
            for k in 0..count {
                let job = &mut *jobs[(start + k) % count];
                if runnable(job) {
                    job.step();
                    turn.steps += 1;
                    ran = true;
                    if !time_left() {
                        break 'frame;
                    }
                }
            }
            if !ran {
                break;
            }
        }
        turn.work_left = jobs.iter().any(|job| runnable(&**job));
        turn
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Counter {
        left: usize,
        done: usize,
        while_interacting: bool,
    }

    impl Job for Counter {
        fn name(&self) -> &'static str {
            "counter"
        }
        fn has_work(&self) -> bool {
            self.left > 0
        }
        fn runs_while_interacting(&self) -> bool {
            self.while_interacting
        }
        fn step(&mut self) {
            self.left -= 1;
            self.done += 1;
        }
    }

    fn counter(left: usize, while_interacting: bool) -> Counter {
        Counter {
            left,
            done: 0,
            while_interacting,
        }
    }

    #[test]
    fn jobs_share_the_budget_and_take_turns_starting() {
        let mut scheduler = Scheduler::default();
        let (mut a, mut b) = (counter(10, false), counter(10, true));
        // A budget of three steps a frame.
        let mut budget = 3;
        let turn = scheduler.run(&mut [&mut a, &mut b], false, || {
            budget -= 1;
            budget > 0
        });
        assert_eq!(
            turn,
            Turn {
                steps: 3,
                work_left: true
            }
        );
        assert_eq!((a.done, b.done), (2, 1));
        // A budget of one step: the other job starts this frame.
        let turn = scheduler.run(&mut [&mut a, &mut b], false, || false);
        assert_eq!(turn.steps, 1);
        assert_eq!((a.done, b.done), (2, 2));
        // While interacting only b runs.
        let turn = scheduler.run(&mut [&mut a, &mut b], true, || true);
        assert_eq!((a.done, b.done), (2, 10));
        assert!(!turn.work_left, "a waits for rest");
        let turn = scheduler.run(&mut [&mut a, &mut b], false, || true);
        assert_eq!((a.done, turn.work_left), (10, false));
        assert_eq!(scheduler.run(&mut [], false, || true), Turn::default());
    }
}

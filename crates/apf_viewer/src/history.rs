//! Undo and redo of whole scenes, with edits grouped by gesture: every change one drag or one
//! widget makes while the pointer is down is a single undo step.

use std::collections::VecDeque;

use apf_core::Scene;

/// The most scenes kept for undo; the oldest is dropped beyond it.
pub const HISTORY_LIMIT: usize = 200;

/// What made an edit, so that the edits of one gesture coalesce. The UI derives it from the
/// widget's id; the document knows nothing of widgets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EditGroup(pub u64);

/// The undo and redo stacks.
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: VecDeque<Scene>,
    redo: Vec<Scene>,
    open_group: Option<EditGroup>,
}

impl History {
    /// Records `previous`, the scene before an edit made by `group`. An edit of the group still
    /// open adds no step: the step already holds the scene before the gesture.
    pub fn record(&mut self, previous: Scene, group: Option<EditGroup>) {
        let coalesce = group.is_some() && group == self.open_group;
        self.open_group = group;
        if coalesce {
            return;
        }
        self.undo.push_back(previous);
        if self.undo.len() > HISTORY_LIMIT {
            self.undo.pop_front();
        }
        self.redo.clear();
    }

    /// Ends the gesture under way: the next edit starts a new step, whatever its group.
    pub fn close_group(&mut self) {
        self.open_group = None;
    }

    /// Replaces `current` by the scene before the last step, kept for redo. Returns whether
    /// there was a step.
    pub fn undo(&mut self, current: &mut Scene) -> bool {
        self.open_group = None;
        match self.undo.pop_back() {
            Some(scene) => {
                self.redo.push(std::mem::replace(current, scene));
                true
            }
            None => false,
        }
    }

    /// Replaces `current` by the scene of the last undone step, kept for undo. Returns whether
    /// there was one.
    pub fn redo(&mut self, current: &mut Scene) -> bool {
        self.open_group = None;
        match self.redo.pop() {
            Some(scene) => {
                self.undo.push_back(std::mem::replace(current, scene));
                true
            }
            None => false,
        }
    }

    /// Whether there is something to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is something to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// The number of undo steps.
    pub fn undo_len(&self) -> usize {
        self.undo.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(sigma: f64) -> Scene {
        let mut scene = Scene::paper_default();
        scene.goal.sigma = sigma;
        scene
    }

    #[test]
    fn a_gesture_is_one_step_and_the_oldest_steps_go_first() {
        let mut history = History::default();
        let drag = Some(EditGroup(7));
        history.record(scene(1.0), drag);
        history.record(scene(2.0), drag);
        assert_eq!(history.undo_len(), 1);
        history.close_group();
        history.record(scene(3.0), drag);
        assert_eq!(history.undo_len(), 2);
        let mut current = scene(4.0);
        assert!(history.undo(&mut current));
        assert_eq!(current, scene(3.0));
        assert!(history.redo(&mut current));
        assert_eq!(current, scene(4.0));
        assert!(!history.can_redo());
        for k in 0..HISTORY_LIMIT + 5 {
            history.record(scene(10.0 + k as f64), None);
        }
        assert_eq!(history.undo_len(), HISTORY_LIMIT);
        // The first steps recorded are the ones dropped.
        let mut oldest = scene(0.0);
        while history.undo(&mut oldest) {}
        assert_eq!(oldest, scene(15.0));
        assert!(!history.undo(&mut oldest));
    }
}

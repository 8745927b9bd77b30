//! The document: the scene being edited, its revision number and its undo history. This is the
//! only place the scene changes, and every change goes through [`apf_core::edit`], which keeps
//! the scene valid (and holds the one `alpha_ratio` rule). No egui here.

use std::collections::BTreeMap;

use apf_core::edit::{self, Element};
use apf_core::{DVec2, Scene};

use crate::error::ViewerError;
use crate::history::{EditGroup, History};

/// An edit of the scene.
#[derive(Clone, Debug, PartialEq)]
pub enum DocumentEdit {
    /// Replace the scene by an edited copy (the parameter editors).
    Replace(Box<Scene>),
    /// Move an element.
    Move(Element, DVec2),
    /// Point the start heading towards a world point.
    HeadingTowards(DVec2),
    /// Set attractor `index`'s absolute intensity α_a.
    SetAlpha(usize, f64),
    /// Set attractor `index`'s intensity as a multiple of its α̃ (eq. 20).
    SetAlphaRatio(usize, f64),
    /// Make attractor `index` hold its α_a or its α/α̃ through later moves.
    Hold(usize, edit::AlphaHold),
    /// Add an obstacle of a kind (a disc, a wall, a polygon) centred at a world point.
    AddObstacle(DVec2, edit::ObstacleKind),
    /// Add a vertex to polygon `obstacles[index]` at a world point, in its nearest edge.
    InsertVertex(usize, DVec2),
    /// Add an attractor at a world point.
    AddAttractor(DVec2),
    /// Remove an obstacle or an attractor.
    Remove(Element),
}

/// The scene, its revision and its history.
#[derive(Clone, Debug)]
pub struct Document {
    scene: Scene,
    revision: u64,
    history: History,
    /// The α/α̃ of each attractor (by index) that held its ratio until an edit took its α̃ away
    /// (the goal moved onto it, say: the core then keeps its α_a): the ratio comes back as soon
    /// as an edit gives α̃ back, so that moving away and back restores the field, until the
    /// attractor's intensity or hold is set otherwise.
    parked_ratios: BTreeMap<usize, f64>,
}

impl Document {
    /// A document holding `scene`, with an empty history. The scene must be valid.
    pub fn new(scene: Scene) -> Self {
        Self {
            scene,
            revision: 0,
            history: History::default(),
            parked_ratios: BTreeMap::new(),
        }
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// A number that grows with every change of the scene (undo and redo included), for the
    /// derived data to know when to recompute.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The undo history.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// Applies an edit made by `group`. Returns whether the scene changed; on error nothing
    /// changed.
    pub fn apply(
        &mut self,
        edit: &DocumentEdit,
        group: Option<EditGroup>,
    ) -> Result<bool, ViewerError> {
        let scene = &self.scene;
        let edited = match edit {
            DocumentEdit::Replace(edited) => edit::settle(scene, (**edited).clone())?,
            DocumentEdit::Move(element, to) => edit::moved(scene, *element, *to)?,
            DocumentEdit::HeadingTowards(to) => edit::heading_towards(scene, *to)?,
            DocumentEdit::SetAlpha(index, alpha) => edit::with_alpha(scene, *index, *alpha)?,
            DocumentEdit::SetAlphaRatio(index, ratio) => {
                edit::with_alpha_ratio(scene, *index, *ratio)?
            }
            DocumentEdit::Hold(index, hold) => edit::holding(scene, *index, *hold)?,
            DocumentEdit::AddObstacle(at, kind) => edit::add_obstacle(scene, *at, *kind)?,
            DocumentEdit::InsertVertex(index, at) => edit::insert_vertex(scene, *index, *at)?,
            DocumentEdit::AddAttractor(at) => edit::add_attractor(scene, *at)?,
            DocumentEdit::Remove(element) => edit::removed(scene, *element)?,
        };
        let edited = self.keep_parked_ratios(edit, edited);
        Ok(self.commit(edited, group))
    }

    /// `edited` (made from the scene by `edit`) with [`Self::parked_ratios`] brought up to date:
    /// a ratio that `edit` turned into an absolute α_a is parked, a parked one comes back where
    /// α̃ exists again, and one whose attractor is set otherwise, removed or renumbered is dropped.
    fn keep_parked_ratios(&mut self, edit: &DocumentEdit, mut edited: Scene) -> Scene {
        let parked = &mut self.parked_ratios;
        match edit {
            DocumentEdit::SetAlpha(index, _)
            | DocumentEdit::SetAlphaRatio(index, _)
            | DocumentEdit::Hold(index, _) => {
                parked.remove(index);
            }
            DocumentEdit::Remove(Element::Attractor(removed)) => {
                *parked = std::mem::take(parked)
                    .into_iter()
                    .filter(|(i, _)| i != removed)
                    .map(|(i, ratio)| (if i > *removed { i - 1 } else { i }, ratio))
                    .collect();
            }
            _ => {}
        }
        if edited.attractors.len() < self.scene.attractors.len()
            && !matches!(edit, DocumentEdit::Remove(Element::Attractor(_)))
        {
            parked.clear();
        }
        for (i, (before, after)) in self
            .scene
            .attractors
            .iter()
            .zip(&edited.attractors)
            .enumerate()
        {
            if let (Some(ratio), None) = (before.alpha_ratio, after.alpha_ratio)
                && !matches!(edit, DocumentEdit::Hold(..) | DocumentEdit::SetAlpha(..))
            {
                parked.insert(i, ratio);
            }
        }
        let waiting: Vec<(usize, f64)> = parked.iter().map(|(i, r)| (*i, *r)).collect();
        for (i, ratio) in waiting {
            let Some(attractor) = edited.attractors.get(i) else {
                parked.remove(&i);
                continue;
            };
            if attractor.alpha_ratio.is_some() {
                parked.remove(&i);
                continue;
            }
            // Holding the ratio needs α̃: refused (and kept parked) until it exists again.
            let restored = edit::holding(&edited, i, edit::AlphaHold::Ratio)
                .and_then(|held| edit::with_alpha_ratio(&held, i, ratio));
            if let Ok(restored) = restored {
                edited = restored;
                parked.remove(&i);
            }
        }
        edited
    }

    /// Loads a whole new scene (a preset, a file, a link) as one undo step. Returns whether the
    /// scene changed.
    pub fn load(&mut self, scene: Scene) -> Result<bool, ViewerError> {
        scene.validate()?;
        self.history.close_group();
        self.parked_ratios.clear();
        Ok(self.commit(scene, None))
    }

    fn commit(&mut self, scene: Scene, group: Option<EditGroup>) -> bool {
        if scene == self.scene {
            return false;
        }
        let previous = std::mem::replace(&mut self.scene, scene);
        self.history.record(previous, group);
        self.revision += 1;
        true
    }

    /// Undoes the last step. Returns whether there was one.
    pub fn undo(&mut self) -> bool {
        // The scene steps back whole, ratios included.
        self.parked_ratios.clear();
        let undone = self.history.undo(&mut self.scene);
        self.revision += u64::from(undone);
        undone
    }

    /// Redoes the last undone step. Returns whether there was one.
    pub fn redo(&mut self) -> bool {
        self.parked_ratios.clear();
        let redone = self.history.redo(&mut self.scene);
        self.revision += u64::from(redone);
        redone
    }

    /// Ends the gesture under way (the pointer was released).
    pub fn end_gesture(&mut self) {
        self.history.close_group();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edits_bump_the_revision_and_undo_restores() {
        let mut document = Document::new(Scene::paper_default());
        let drag = Some(EditGroup(1));
        for k in 1..=5 {
            let to = DVec2::new(0.64, -0.46 - 0.05 * f64::from(k));
            assert_eq!(
                document.apply(&DocumentEdit::Move(Element::Attractor(0), to), drag),
                Ok(true)
            );
        }
        assert_eq!(document.revision(), 5);
        document.end_gesture();
        assert_eq!(document.history().undo_len(), 1, "one drag, one step");
        assert!(document.undo());
        assert_eq!(document.scene(), &Scene::paper_default());
        assert!(!document.undo());
        assert!(document.redo());
        assert_eq!(document.scene().attractors[0].position.y, -0.46 - 0.25);
        // A refused edit changes nothing, not even the revision.
        let revision = document.revision();
        let error = document
            .apply(&DocumentEdit::Remove(Element::Obstacle(3)), None)
            .expect_err("no such obstacle");
        assert_eq!(
            error.to_string(),
            "That change was not made: obstacles[3]: no such element in the scene."
        );
        assert_eq!(document.revision(), revision);
        // An edit that changes nothing is not a step.
        let same = document.scene().clone();
        assert_eq!(
            document.apply(&DocumentEdit::Replace(Box::new(same)), None),
            Ok(false)
        );
    }

    #[test]
    fn a_ratio_lost_to_a_move_comes_back_when_the_move_is_undone_by_hand() {
        let paper = Scene::paper_default();
        assert!(
            paper.attractors[0].alpha_ratio.is_some(),
            "the paper holds α/α̃"
        );
        let mut document = Document::new(paper.clone());
        let goal = paper.goal.position;
        let onto = paper.attractors[0].position + DVec2::new(0.05, 0.0);
        // The goal next to the attractor: no α̃ there, so the core keeps α_a.
        let moved = |document: &mut Document, to| {
            document
                .apply(&DocumentEdit::Move(Element::Goal, to), None)
                .expect("valid");
            document.end_gesture();
        };
        moved(&mut document, onto);
        assert_eq!(document.scene().attractors[0].alpha_ratio, None);
        // Back where it was (two gestures): the ratio is back, and with it the field.
        moved(&mut document, goal);
        assert_eq!(document.scene(), &paper);
        // An intensity set while α̃ is away is the user's choice: it stays absolute.
        moved(&mut document, onto);
        document
            .apply(&DocumentEdit::SetAlpha(0, 0.05), None)
            .expect("valid");
        moved(&mut document, goal);
        assert_eq!(document.scene().attractors[0].alpha_ratio, None);
        assert_eq!(document.scene().attractors[0].alpha, Some(0.05));
    }

    #[test]
    fn typing_an_attractor_near_the_goal_keeps_its_alpha() {
        // The parameter editor replaces the scene; the alpha_ratio rule applies to it too.
        let mut document = Document::new(Scene::paper_default());
        let before = document.scene().resolved_alphas().expect("valid")[0];
        let mut typed = document.scene().clone();
        typed.attractors[0].position = typed.goal.position + DVec2::new(0.05, 0.0);
        assert_eq!(
            document.apply(&DocumentEdit::Replace(Box::new(typed)), None),
            Ok(true)
        );
        assert_eq!(document.scene().attractors[0].alpha, Some(before));
    }
}

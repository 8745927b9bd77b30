//! The preset scenes, compiled in from `assets/scenes/*.json` (no run-time I/O).

use crate::scene::Scene;

/// A named preset scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Preset {
    /// The name used by `apf preset NAME` and the viewer.
    pub name: &'static str,
    /// A one-line description.
    pub description: &'static str,
    /// The scene file.
    pub json: &'static str,
}

macro_rules! preset {
    ($name:literal, $description:literal) => {
        Preset {
            name: $name,
            description: $description,
            json: include_str!(concat!("../../../assets/scenes/", $name, ".json")),
        }
    };
}

/// Every preset, sorted by name.
pub const PRESETS: &[Preset] = &[
    preset!(
        "corridor-two-attractors",
        "Two obstacles in a row and two attractors that route the robot below both (beyond the paper)."
    ),
    preset!(
        "crossing-obstacle",
        "An obstacle crosses the straight path and hits the robot; the attractor attached beside it leads the robot round behind it (beyond the paper)."
    ),
    preset!(
        "paper-fig2b-local-minimum",
        "Figure 2b: α_a = 1.5 α̃, above the bound, so a local minimum traps the robot."
    ),
    preset!(
        "paper-test1",
        "Test 1: x_s = (0, 0.05), attractor at (0.64, −0.46) with α_a = 0.8 α̃."
    ),
    preset!(
        "paper-test1-short-sight",
        "Test 1 with the attractor attached to the obstacle and a sensing range of 0.4 m: both act only once the obstacle is near, and the clearance halves (beyond the paper)."
    ),
    preset!(
        "paper-test1-short-sight-noisy",
        "The short-sighted test 1 with 5 cm of sensor noise (seed 1); sweep robot.seed for the spread (beyond the paper)."
    ),
    preset!("paper-test1-ys010", "Test 1 with y_s = 0.10 m."),
    preset!("paper-test1-ys015", "Test 1 with y_s = 0.15 m."),
    preset!("paper-test2", "Test 2: test 1 without the local attractor."),
    preset!("paper-test3", "Test 3: α_a = 0.9 α̃."),
    preset!("paper-test3-alpha040", "Test 3: α_a = 0.4 α̃."),
    preset!("paper-test3-alpha060", "Test 3: α_a = 0.6 α̃."),
    preset!(
        "polygon-l-shape",
        "An L-shaped polygon whose concave corner traps the robot; the attractor below it leads the robot round (beyond the paper)."
    ),
    preset!(
        "room-with-a-door",
        "A room of five walls with a door; the attractor at the door brings the robot through, without it the robot is stuck against the wall (beyond the paper)."
    ),
];

/// The preset called `name`: by its name or, for the paper's, by its short name (the viewer's
/// button: `test1` for `paper-test1`).
pub fn preset(name: &str) -> Option<&'static Preset> {
    PRESETS
        .iter()
        .find(|p| p.name == name || p.short_name() == name)
}

impl Preset {
    /// The name without its `paper-` prefix: what the viewer's button shows, and another name
    /// `apf preset` answers to.
    pub fn short_name(&self) -> &'static str {
        self.name.strip_prefix("paper-").unwrap_or(self.name)
    }

    /// The parsed scene. Every preset is valid (a test checks it), so this only fails if the
    /// compiled-in file is broken.
    pub fn scene(&self) -> Result<Scene, crate::SceneError> {
        Scene::from_json(self.json)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_s_numeric_onset_is_known_within_the_default_budget() {
        // A preset a teacher opens should not say "the search ran out of work": the L-shaped
        // polygon's took 100–200 M term evaluations, past the old budget of 100 M.
        for p in PRESETS {
            let scene = p.scene().expect("valid");
            let field = crate::Field::new(&scene).expect("valid");
            let report = crate::analysis::report::analyze_field(
                &scene,
                &field,
                crate::analysis::AnalysisOptions::default(),
            );
            for (k, a) in report.attractors.iter().enumerate() {
                assert!(!a.numeric_onset_incomplete, "{} attractor {k}", p.name);
            }
        }
    }

    #[test]
    fn presets_parse_and_are_sorted() {
        assert!(PRESETS.windows(2).all(|w| w[0].name < w[1].name));
        for p in PRESETS {
            p.scene().unwrap_or_else(|e| panic!("{}: {e}", p.name));
        }
        assert_eq!(preset("paper-test1").map(|p| p.name), Some("paper-test1"));
        assert_eq!(preset("nope"), None);
        // The short names are names too, of one preset each.
        assert_eq!(preset("test1").map(|p| p.name), Some("paper-test1"));
        assert_eq!(
            preset("room-with-a-door").map(|p| p.name),
            Some("room-with-a-door")
        );
        for p in PRESETS {
            assert_eq!(preset(p.short_name()), Some(p), "{}", p.name);
            let taken = PRESETS.iter().filter(|q| q.name == p.short_name()).count();
            assert!(taken == usize::from(p.short_name() == p.name), "{}", p.name);
        }
    }
}

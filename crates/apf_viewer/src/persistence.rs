//! What is stored between visits: the scene and the settings, under two keys, so that a stored
//! value that cannot be read costs only itself. State stored by earlier versions under one key
//! is read too.

use apf_core::Scene;

use crate::settings::Settings;

/// The storage key of the scene, stored as scene-file JSON.
pub const SCENE_KEY: &str = "apf_lab_scene";
/// The storage key of the [`Settings`], stored as JSON.
pub const SETTINGS_KEY: &str = "apf_lab_settings";
/// The single key of earlier versions: `{"scene": …, the settings' fields…}`.
pub const LEGACY_KEY: &str = "apf_lab_state";

/// The stored texts, as read from storage.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stored {
    /// The scene's text.
    pub scene: Option<String>,
    /// The settings' text.
    pub settings: Option<String>,
}

impl Stored {
    /// Reads the stored texts, falling back on the legacy key.
    pub fn read(get: impl Fn(&str) -> Option<String>) -> Self {
        let stored = Self {
            scene: get(SCENE_KEY),
            settings: get(SETTINGS_KEY),
        };
        if stored.scene.is_some() || stored.settings.is_some() {
            return stored;
        }
        let Some(legacy) = get(LEGACY_KEY) else {
            return stored;
        };
        // The legacy state's settings are the same fields beside `scene`, which
        // `Settings` ignores.
        let scene = serde_json::from_str::<serde_json::Value>(&legacy)
            .ok()
            .and_then(|value| value.get("scene").map(ToString::to_string));
        Self {
            scene: Some(scene.unwrap_or(legacy.clone())),
            settings: Some(legacy),
        }
    }
}

/// The scene and settings restored from storage, and a notice for what could not be read.
pub fn restore(stored: &Stored) -> (Scene, Settings, Option<String>) {
    let mut notices = Vec::new();
    let scene = match stored.scene.as_deref().map(Scene::from_json) {
        None => Scene::paper_default(),
        Some(Ok(scene)) => scene,
        Some(Err(e)) => {
            // The problem alone: the stored scene is replaced, so "your scene is unchanged"
            // would not hold.
            notices.push(format!(
                "The saved scene could not be read ({}); starting from the default scene.",
                crate::error::plain_scene_error(&e)
            ));
            Scene::paper_default()
        }
    };
    let settings = match stored
        .settings
        .as_deref()
        .map(serde_json::from_str::<Settings>)
    {
        None => Settings::default(),
        Some(Ok(settings)) => settings,
        Some(Err(e)) => {
            notices.push(format!(
                "The saved settings could not be read ({}); using the default settings.",
                apf_core::text::sanitize_message(&e.to_string())
            ));
            Settings::default()
        }
    };
    let settings = settings.sanitized(scene.attractors.len());
    let notice = (!notices.is_empty()).then(|| notices.join(" "));
    (scene, settings, notice)
}

/// The texts to store for `scene` and `settings`.
pub fn texts(scene: &Scene, settings: &Settings) -> [(&'static str, String); 2] {
    [
        (SCENE_KEY, scene.to_json()),
        (
            SETTINGS_KEY,
            // Settings hold only numbers, strings, booleans and enums: serialisation cannot fail.
            serde_json::to_string(settings).expect("settings serialise to JSON"),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn read(map: &HashMap<&str, String>) -> Stored {
        Stored::read(|key| map.get(key).cloned())
    }

    #[test]
    fn each_key_fails_alone() {
        let mut scene = Scene::paper_default();
        scene.goal.sigma = 0.7;
        let settings = Settings {
            isoline_count: 9,
            ..Settings::default()
        };
        let mut map: HashMap<&str, String> = texts(&scene, &settings).into_iter().collect();
        assert_eq!(
            restore(&read(&map)),
            (scene.clone(), settings.clone(), None)
        );
        map.insert(SETTINGS_KEY, "{ not json".to_owned());
        let (kept, defaults, notice) = restore(&read(&map));
        assert_eq!((kept, defaults), (scene.clone(), Settings::default()));
        assert!(notice.is_some_and(|n| n.contains("settings could not be read")));
        map.insert(
            SCENE_KEY,
            r#"{"goal": {"position": [0, 0], "sigma": -1}}"#.to_owned(),
        );
        let (fallback, _, notice) = restore(&read(&map));
        assert_eq!(fallback, Scene::paper_default());
        let notice = notice.expect("notice");
        assert!(
            notice.contains("goal.sigma") && notice.contains("default scene"),
            "{notice}"
        );
        // The scene is replaced, so the notice does not say it is unchanged.
        assert!(!notice.contains("unchanged"), "{notice}");
    }

    #[test]
    fn the_legacy_key_is_read() {
        let mut scene = Scene::paper_default();
        scene.goal.sigma = 0.9;
        let mut legacy = serde_json::to_value(Settings {
            speed: 8.0,
            ..Settings::default()
        })
        .expect("json");
        legacy["scene"] = serde_json::from_str(&scene.to_json()).expect("json");
        let map = HashMap::from([(LEGACY_KEY, legacy.to_string())]);
        let (restored, settings, notice) = restore(&read(&map));
        assert_eq!((restored, settings.speed, notice), (scene, 8.0, None));
    }
}

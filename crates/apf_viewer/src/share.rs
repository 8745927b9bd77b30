//! Scene text in and out: `#scene=` share links (base64url JSON) and size-limited loading.

use apf_core::Scene;
use base64::Engine as _;
use base64::engine::general_purpose::{URL_SAFE, URL_SAFE_NO_PAD};

/// The largest scene text accepted, in bytes: the core's limit, the same for the CLI, pasted
/// JSON, uploads, share links and stored state.
pub use apf_core::scene::MAX_SCENE_BYTES;

/// The fragment key of a share link: `#scene=…`.
pub const FRAGMENT_KEY: &str = "scene=";

/// Parses scene-file text, refusing text over [`MAX_SCENE_BYTES`]. The error is one line.
pub fn scene_from_text(text: &str) -> Result<Scene, String> {
    Scene::from_json(text).map_err(|e| e.to_string())
}

/// The fragment of a share link for `scene`: `#scene=` followed by its compact JSON in base64url
/// without padding.
pub fn fragment_for(scene: &Scene) -> String {
    format!("#{FRAGMENT_KEY}{}", URL_SAFE_NO_PAD.encode(scene.to_json()))
}

/// Whether `fragment` (with or without its leading `#`) carries a scene.
pub fn has_scene(fragment: &str) -> bool {
    fragment
        .trim_start_matches('#')
        .split('&')
        .any(|part| part.starts_with(FRAGMENT_KEY))
}

/// Decodes the scene of a share-link fragment (with or without the leading `#`). Padded base64url
/// is accepted as well as unpadded. The error is one line, prefixed with `share link:`.
pub fn scene_from_fragment(fragment: &str) -> Result<Scene, String> {
    let encoded = fragment
        .trim_start_matches('#')
        .split('&')
        .find_map(|part| part.strip_prefix(FRAGMENT_KEY))
        .ok_or_else(|| "share link: no `scene=` in the URL fragment".to_owned())?;
    if encoded.len() > MAX_SCENE_BYTES * 4 / 3 + 4 {
        return Err("share link: the scene is too large".to_owned());
    }
    let bytes = if encoded.ends_with('=') {
        URL_SAFE.decode(encoded)
    } else {
        URL_SAFE_NO_PAD.decode(encoded)
    }
    .map_err(|e| format!("share link: not base64url ({e})"))?;
    Scene::from_json_bytes(&bytes).map_err(|e| format!("share link: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_padded_and_unpadded() {
        let scene = Scene::paper_default();
        let fragment = fragment_for(&scene);
        assert!(!fragment.ends_with('='));
        assert!(has_scene(&fragment));
        assert_eq!(scene_from_fragment(&fragment), Ok(scene.clone()));
        let padded = format!("#scene={}", URL_SAFE.encode(scene.to_json()));
        assert_eq!(scene_from_fragment(&padded), Ok(scene));
    }

    #[test]
    fn bad_links_give_one_line() {
        for bad in ["#scene=!!!", "#nothing", "#scene=e30"] {
            let error = scene_from_fragment(bad).expect_err(bad);
            assert!(error.starts_with("share link:"), "{error}");
            assert!(!error.contains('\n'), "{error}");
        }
        assert!(scene_from_text(&" ".repeat(MAX_SCENE_BYTES + 1)).is_err());
    }
}

//! Scene text in and out: `#scene=` share links (base64url JSON) and size-limited loading.

use apf_core::Scene;

use crate::error::{LinkProblem, ViewerError};
use base64::Engine as _;
use base64::engine::general_purpose::{URL_SAFE, URL_SAFE_NO_PAD};

/// The largest scene text accepted, in bytes: the core's limit, the same for the CLI, pasted
/// JSON, uploads, share links and stored state.
pub use apf_core::scene::MAX_SCENE_BYTES;

/// The fragment key of a share link: `#scene=…`.
pub const FRAGMENT_KEY: &str = "scene=";

/// Parses scene-file text, refusing text over [`MAX_SCENE_BYTES`]. The error is one line.
pub fn scene_from_text(text: &str) -> Result<Scene, ViewerError> {
    Ok(Scene::from_json(text)?)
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
/// is accepted as well as unpadded. The error is one line that says what is wrong with the link.
pub fn scene_from_fragment(fragment: &str) -> Result<Scene, ViewerError> {
    let link = ViewerError::ShareLink;
    let encoded = fragment
        .trim_start_matches('#')
        .split('&')
        .find_map(|part| part.strip_prefix(FRAGMENT_KEY))
        .ok_or(link(LinkProblem::NoScene))?;
    if encoded.len() > MAX_SCENE_BYTES * 4 / 3 + 4 {
        return Err(link(LinkProblem::TooLarge));
    }
    let bytes = if encoded.ends_with('=') {
        URL_SAFE.decode(encoded)
    } else {
        URL_SAFE_NO_PAD.decode(encoded)
    }
    .map_err(|_| link(LinkProblem::Garbled))?;
    Scene::from_json_bytes(&bytes).map_err(|e| link(LinkProblem::of_scene_error(e)))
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
            let error = scene_from_fragment(bad).expect_err(bad).to_string();
            assert!(
                error.starts_with("This link does not hold a scene: "),
                "{error}"
            );
            assert!(error.ends_with("Your scene is unchanged."), "{error}");
            assert!(!error.contains('\n'), "{error}");
        }
        assert!(scene_from_text(&" ".repeat(MAX_SCENE_BYTES + 1)).is_err());
        let huge = format!(
            "#scene={}",
            URL_SAFE_NO_PAD.encode(" ".repeat(MAX_SCENE_BYTES + 1))
        );
        let error = scene_from_fragment(&huge)
            .expect_err("too large")
            .to_string();
        assert!(error.contains("larger than the limit of"), "{error}");
        // A share link of a JSON array is refused like the file would be.
        let array = format!("#scene={}", URL_SAFE_NO_PAD.encode("[[[1,2]]]"));
        assert_eq!(
            scene_from_fragment(&array).map_err(|e| e.to_string()),
            Err(
                "This link does not hold a scene: its scene is not valid (scene: must be a JSON \
                 object, got an array). Your scene is unchanged."
                    .to_owned()
            )
        );
    }

    fn check_one_line(result: Result<Scene, ViewerError>) {
        if let Err(error) = result {
            let error = error.to_string();
            assert!(!error.chars().any(char::is_control), "{error:?}");
            assert!(error.chars().count() <= 700, "{} chars", error.len());
        }
    }

    /// 512 cases in CI; `PROPTEST_CASES=100000` for a long run.
    fn fuzz_cases() -> u32 {
        std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(512)
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(fuzz_cases()))]

        /// Any fragment, however broken, gives a scene or one clean line, never a panic.
        #[test]
        fn any_fragment_decodes_or_fails_in_one_line(fragment in "\\PC{0,200}") {
            check_one_line(scene_from_fragment(&fragment));
            check_one_line(scene_from_fragment(&format!("#scene={fragment}")));
        }

        /// Any bytes behind a well-formed link: the decoder and the parser never panic.
        #[test]
        fn any_bytes_in_a_link_decode_or_fail_in_one_line(
            bytes in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..300)
        ) {
            check_one_line(scene_from_fragment(&format!("#scene={}", URL_SAFE_NO_PAD.encode(&bytes))));
            check_one_line(scene_from_fragment(&format!("#scene={}", URL_SAFE.encode(&bytes))));
        }
    }
}

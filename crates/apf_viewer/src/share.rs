//! Scene text in and out: `#scene=` share links (base64url JSON, with the robot model the run
//! is shown for) and size-limited loading.

use apf_core::Scene;
use apf_core::sim::Model;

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

/// The fragment key of the robot model a share link shows the run of: `&model=point`.
pub const MODEL_KEY: &str = "model=";

/// The fragment of a share link for `scene` with the run of `model`: `#scene=` followed by its
/// compact JSON in base64url without padding, then `&model=` and the model's name
/// ([`Model::name`]) where it is not the paper's unicycle (a link without it shows the unicycle).
pub fn fragment_for(scene: &Scene, model: Model) -> String {
    let encoded = URL_SAFE_NO_PAD.encode(scene.to_json());
    match model {
        Model::Unicycle => format!("#{FRAGMENT_KEY}{encoded}"),
        model => format!("#{FRAGMENT_KEY}{encoded}&{MODEL_KEY}{}", model.name()),
    }
}

/// What a share link holds: its scene, and the robot model whose run it shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The scene.
    pub scene: Scene,
    /// The robot model the link names, `None` where it names none (the unicycle's run, as
    /// links before the model was added show).
    pub model: Option<Model>,
    /// A name after `model=` that is no model's, cut to 40 characters: the scene still opens,
    /// with the model left as it was.
    pub unknown_model: Option<String>,
}

/// The robot model a share-link fragment names: `Ok(None)` where it names none, `Err` with the
/// name (cut short: a link is anyone's text) where it is neither model.
fn model_from_fragment(fragment: &str) -> Result<Option<Model>, String> {
    fragment
        .trim_start_matches('#')
        .split('&')
        .find_map(|part| part.strip_prefix(MODEL_KEY))
        .map(|name| Model::from_name(name).ok_or_else(|| name.chars().take(40).collect()))
        .transpose()
}

/// The scene and the robot model of a share-link fragment ([`scene_from_fragment`]); the error
/// is the scene's.
pub fn link_from_fragment(fragment: &str) -> Result<Link, ViewerError> {
    let scene = scene_from_fragment(fragment)?;
    let (model, unknown_model) = match model_from_fragment(fragment) {
        Ok(model) => (model, None),
        Err(name) => (None, Some(name)),
    };
    Ok(Link {
        scene,
        model,
        unknown_model,
    })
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
    fn the_model_travels_with_the_scene() {
        let scene = Scene::paper_default();
        let link = |fragment: &str| link_from_fragment(fragment).expect("a scene");
        let point = fragment_for(&scene, Model::Point);
        assert!(point.ends_with("&model=point"), "{point}");
        assert_eq!(link(&point).model, Some(Model::Point));
        assert_eq!(link(&point).scene, scene);
        // The unicycle is what a link without a model shows, as links did before.
        let unicycle = fragment_for(&scene, Model::Unicycle);
        assert!(!unicycle.contains('&'));
        assert_eq!(link(&unicycle).model, None);
        let unicycle_named = format!("{unicycle}&model=unicycle");
        assert_eq!(link(&unicycle_named).model, Some(Model::Unicycle));
        // A model it does not know leaves the scene whole, and the name cut short.
        let bad = link(&format!("{unicycle}&model=tank{}", "k".repeat(100)));
        assert_eq!(bad.scene, scene);
        assert_eq!(bad.model, None);
        assert_eq!(bad.unknown_model, Some(format!("tank{}", "k".repeat(36))));
        assert_eq!(link(&point).unknown_model, None);
    }

    #[test]
    fn round_trip_padded_and_unpadded() {
        let scene = Scene::paper_default();
        let fragment = fragment_for(&scene, Model::Unicycle);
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
            assert!(error.starts_with("This link cannot be opened: "), "{error}");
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
                "This link cannot be opened: its scene is not valid (scene: must be a JSON \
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

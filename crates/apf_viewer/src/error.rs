//! The viewer's errors: typed, each shown as one line in the status bar, written for the person
//! at the screen: what happened and what to do. The scene the user had is never changed by a
//! command that fails, and the scene-text errors say so.

use apf_core::SceneError;
use apf_core::edit::EditError;
use apf_core::text::plain_json_syntax;

/// Why a command could not be carried out.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ViewerError {
    /// A value typed into a field is not a number the field takes.
    #[error("That value was not taken: {0}. The field keeps its value.")]
    Typed(String),
    /// An edit would make the scene invalid.
    #[error("That change was not made: {0}.")]
    Edit(#[from] EditError),
    /// Scene text (a file or pasted JSON) is not a valid scene.
    #[error("This is not a scene APF Lab can open: {}. Your scene is unchanged.", plain_scene_error(.0))]
    Scene(#[from] SceneError),
    /// A `#scene=` share link cannot be read.
    #[error("This link cannot be opened: {0}. Your scene is unchanged.")]
    ShareLink(LinkProblem),
    /// A `#scene=` share link cannot be read on a first visit, when there is no scene of the
    /// user's to keep.
    #[error("This link cannot be opened: {0}. The paper's scene is shown instead.")]
    ShareLinkOnFirstVisit(LinkProblem),
    /// A share link's `model=` names no robot model; its scene was opened all the same.
    #[error(
        "This link's robot model “{0}” is neither “unicycle” nor “point”: its scene is shown, \
         with the robot model as it was."
    )]
    UnknownModel(String),
    /// A sweep cannot start or stopped at a member.
    #[error("The sweep could not run: {0}.")]
    Sweep(String),
    /// The figure cannot be made.
    #[error("The figure could not be made: {0}.")]
    Figure(#[from] apf_figure::FigureError),
    /// An export has nothing to export, or the file could not be delivered.
    #[error("Nothing was exported: {0}.")]
    Export(String),
    /// The file picker could not open.
    #[error("The file could not be opened: {0}.")]
    Import(String),
}

/// What is wrong with a share link.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LinkProblem {
    /// The address has no `#scene=` part.
    #[error("the address has no #scene= part; ask for the link again")]
    NoScene,
    /// The encoded scene is over the size limit.
    #[error(
        "its scene is larger than the limit of {} bytes",
        apf_core::scene::MAX_SCENE_BYTES
    )]
    TooLarge,
    /// The text after `#scene=` is not what a share link holds (cut short or altered).
    #[error("the link was cut short or altered on its way; copy it again from its sender")]
    Garbled,
    /// The link decodes to a scene that does not validate.
    #[error("its scene is not valid ({})", plain_scene_error(.0))]
    Invalid(SceneError),
}

impl LinkProblem {
    /// The problem of a link whose bytes decoded but did not parse as a scene: a JSON syntax
    /// error means the text was damaged; anything else is a real, invalid scene.
    pub fn of_scene_error(error: SceneError) -> Self {
        match &error {
            SceneError::TooLarge { .. } => Self::TooLarge,
            SceneError::Syntax { field, message }
                if plain_json_syntax(field, message).is_some() =>
            {
                Self::Garbled
            }
            _ => Self::Invalid(error),
        }
    }
}

/// A scene error in plain words: JSON syntax errors rephrased, the rest as the core wrote them
/// (they name the field and the problem).
pub fn plain_scene_error(error: &SceneError) -> String {
    match error {
        SceneError::Syntax { field, message } => match plain_json_syntax(field, message) {
            Some(words) if field == "scene" => words,
            Some(words) => format!("{words}, in {field}"),
            None => error.to_string(),
        },
        _ => error.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn syntax(message: &str) -> SceneError {
        SceneError::Syntax {
            field: "scene".to_owned(),
            message: message.to_owned(),
        }
    }

    #[test]
    fn json_syntax_errors_read_as_plain_words_with_the_place() {
        let error = ViewerError::Scene(syntax("expected value at line 1 column 1"));
        assert_eq!(
            error.to_string(),
            "This is not a scene APF Lab can open: the text is not JSON (a scene file starts \
             with {) (line 1, column 1). Your scene is unchanged."
        );
        let error = ViewerError::Scene(syntax("EOF while parsing an object at line 3 column 0"));
        assert!(error.to_string().contains("cut short"), "{error}");
    }

    #[test]
    fn field_errors_keep_the_field_name() {
        let error = ViewerError::Scene(SceneError::NotPositive {
            field: "goal.sigma".to_owned(),
            value: -1.0,
        });
        let text = error.to_string();
        assert!(text.contains("goal.sigma"), "{text}");
        assert!(text.ends_with("Your scene is unchanged."), "{text}");
    }

    #[test]
    fn a_damaged_link_says_so_and_an_invalid_scene_says_why() {
        let damaged = LinkProblem::of_scene_error(syntax("expected value at line 1 column 1"));
        assert_eq!(damaged, LinkProblem::Garbled);
        let invalid = LinkProblem::of_scene_error(SceneError::NotPositive {
            field: "goal.sigma".to_owned(),
            value: 0.0,
        });
        assert!(matches!(invalid, LinkProblem::Invalid(_)));
        let text = ViewerError::ShareLink(invalid).to_string();
        assert!(
            text.starts_with("This link cannot be opened: its scene is not valid (goal.sigma"),
            "{text}"
        );
    }
}

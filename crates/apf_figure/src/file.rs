//! A figure as a file: its format, and the bytes, name and MIME type that a caller writes or
//! offers for download.

use crate::FigureError;

/// The file format of a figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureFormat {
    /// A self-contained SVG document.
    Svg,
    /// A PNG rasterised by resvg with the bundled font (the `png` feature).
    Png,
}

impl FigureFormat {
    /// The format of a file name by its extension, `.svg` or `.png`; `None` for any other.
    pub fn from_extension(name: &str) -> Option<Self> {
        let extension = name.rsplit_once('.')?.1;
        match extension {
            "svg" => Some(Self::Svg),
            "png" => Some(Self::Png),
            _ => None,
        }
    }

    /// The extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Self::Svg => "svg",
            Self::Png => "png",
        }
    }

    /// The MIME type.
    pub fn mime(self) -> &'static str {
        match self {
            Self::Svg => "image/svg+xml",
            Self::Png => "image/png",
        }
    }

    /// `svg` as the bytes of a file of this format (rasterised for PNG).
    pub fn encode(self, svg: String) -> Result<Vec<u8>, FigureError> {
        match self {
            Self::Svg => Ok(svg.into_bytes()),
            #[cfg(feature = "png")]
            Self::Png => crate::svg_to_png(&svg),
            #[cfg(not(feature = "png"))]
            Self::Png => Err(FigureError::Render(
                "this build of apf_figure has no PNG output (the `png` feature)".to_owned(),
            )),
        }
    }
}

/// A figure ready to write or download.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FigureFile {
    /// The suggested file name, e.g. `figure-2a.svg`.
    pub name: String,
    /// Its MIME type.
    pub mime: &'static str,
    /// Its content.
    pub bytes: Vec<u8>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_follow_the_extension() {
        assert_eq!(
            FigureFormat::from_extension("a/b.svg"),
            Some(FigureFormat::Svg)
        );
        assert_eq!(
            FigureFormat::from_extension("fig.png"),
            Some(FigureFormat::Png)
        );
        assert_eq!(FigureFormat::from_extension("fig.jpg"), None);
        assert_eq!(FigureFormat::from_extension("svg"), None);
        assert_eq!(FigureFormat::Png.mime(), "image/png");
        assert_eq!(
            FigureFormat::Svg.encode("<svg/>".to_owned()),
            Ok(b"<svg/>".to_vec())
        );
    }
}

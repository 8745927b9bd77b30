//! `apf figure`: the figures of the paper, listed or regenerated through `apf_figure::paper`.

use std::path::Path;

use apf_figure::paper::{self, FIGURES};
use apf_figure::{FigureError, FigureFormat};

use crate::cli_error::CliError;
use crate::io::{print, write_file};

/// `apf figure list`: one line per figure, its ID and its title, in the paper's order; or, with
/// `json`, an array of objects with every field of the table.
pub fn list(json: bool) -> Result<(), CliError> {
    if json {
        let rows: Vec<serde_json::Value> = FIGURES
            .iter()
            .map(|f| {
                serde_json::json!({
                    "id": f.id,
                    "title": f.title,
                    "kind": f.kind.name(),
                    "preset": f.preset,
                    "change": f.change,
                    "size": format!("{}x{}", f.size.0, f.size.1),
                    "paper_caption": f.paper_caption,
                    // The family of runs as `apf render --sweep` arguments, and the values
                    // the figure draws: all of them, or a few (12a: the paper's three of six).
                    "sweep": f.sweep.map(|s| serde_json::json!({
                        "param": s.path,
                        "from": s.from,
                        "to": s.to,
                        "count": s.count,
                        "drawn": s.drawn_values(),
                    })),
                })
            })
            .collect();
        return print(&serde_json::to_string_pretty(&rows).map_err(CliError::internal)?);
    }
    let width = FIGURES.iter().map(|f| f.id.len()).max().unwrap_or(0);
    let lines: Vec<String> = FIGURES
        .iter()
        .map(|f| format!("{:<width$}  {}", f.id, f.title))
        .collect();
    print(&lines.join("\n"))
}

/// `apf figure ID --out FILE [--size WxH]`: the figure as SVG or PNG, by the extension of `out`.
pub fn write(id: &str, out: Option<&Path>, size: Option<&str>) -> Result<(), CliError> {
    let figure = paper::find(id)
        .ok_or_else(|| CliError::Usage(FigureError::UnknownFigure(id.to_owned()).problem()))?;
    let out = out.ok_or_else(|| {
        CliError::Usage(format!(
            "--out: give the file to write, e.g. --out figure-{}.svg or .png",
            figure.id
        ))
    })?;
    let format = out
        .to_str()
        .and_then(FigureFormat::from_extension)
        .ok_or_else(|| {
            CliError::Usage(format!(
                "--out {}: the file must end in .svg or .png",
                out.display()
            ))
        })?;
    let size = size
        .map(apf_figure::parse_size)
        .transpose()
        .map_err(|e| CliError::paper_figure(figure.id, e))?;
    let file =
        paper::render(figure.id, size, format).map_err(|e| CliError::paper_figure(figure.id, e))?;
    write_file(out, &file.bytes)
}

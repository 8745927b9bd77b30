//! The CLI's reads and writes: bounded scene input, standard output that tolerates a closed pipe,
//! and output files that never overwrite the input and never end half-written.

use std::io::{ErrorKind, Read, Write};
use std::path::{Path, PathBuf};

use apf_core::Scene;
use apf_core::scene::MAX_SCENE_BYTES;

use crate::cli_error::CliError;

/// Reads and validates a scene file (`-` reads standard input). At most [`MAX_SCENE_BYTES`] are
/// read: a larger input (even an endless one, `/dev/zero`) is refused after that many bytes, in
/// bounded memory and time.
pub fn load_scene(path: &Path) -> Result<Scene, CliError> {
    let bytes = if path == Path::new("-") {
        read_bounded(std::io::stdin().lock()).map_err(|e| CliError::read(path, &e))?
    } else {
        let file = std::fs::File::open(path).map_err(|e| CliError::read(path, &e))?;
        read_bounded(file).map_err(|e| CliError::read(path, &e))?
    };
    Scene::from_json_bytes(&bytes).map_err(|e| CliError::scene(path, e))
}

/// The largest time `--at` accepts, in seconds (about 3 000 years).
pub const MAX_AT: f64 = 1e11;

/// `scene` frozen at time `at` (`--at`, in seconds): moving obstacles where they are then.
/// Refuses a negative, non-finite or absurd time with one line, and a time at which a moving
/// obstacle has left the bounds a scene's coordinates keep (a fault of `--at`, not of the file).
pub fn frozen_at(scene: &Scene, at: f64, path: &Path) -> Result<Scene, CliError> {
    if !(at.is_finite() && (0.0..=MAX_AT).contains(&at)) {
        return Err(CliError::Usage(format!(
            "--at: must be a time from 0 to {} s, got {}",
            apf_core::text::Num(MAX_AT),
            apf_core::text::Num(at)
        )));
    }
    let frozen = scene.frozen_at(at).map_err(|e| CliError::scene(path, e))?;
    frozen.validate().map_err(|e| {
        CliError::Usage(format!(
            "--at: at t = {} s the moving scene is out of bounds: {e}",
            apf_core::text::Num(at)
        ))
    })?;
    Ok(frozen)
}

/// Reads up to one byte more than [`MAX_SCENE_BYTES`], so that a too-large input is detected
/// without reading it all.
fn read_bounded(reader: impl Read) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    reader
        .take(MAX_SCENE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// Prints `text` and a newline on standard output. A closed pipe (`apf presets | head -1`)
/// becomes [`CliError::ClosedPipe`], which ends the process quietly with status 0.
pub fn print(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.write_all(b"\n"))
        .and_then(|()| out.flush())
        .map_err(stdout_error)
}

/// Prints `text` as is (no newline added), like [`print()`].
pub fn print_raw(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(stdout_error)
}

fn stdout_error(error: std::io::Error) -> CliError {
    if error.kind() == ErrorKind::BrokenPipe {
        CliError::ClosedPipe
    } else {
        CliError::write(Path::new("standard output"), &error)
    }
}

/// Refuses an output path that is one of the inputs, also through a symlink or another spelling
/// of the same path. `flag` names the option (`--out`, `--csv`).
pub fn check_not_input(flag: &str, output: &Path, inputs: &[&Path]) -> Result<(), CliError> {
    let Ok(output_canonical) = output.canonicalize() else {
        // It does not exist yet, so it cannot be an input.
        return Ok(());
    };
    for input in inputs {
        if *input == Path::new("-") {
            continue;
        }
        if input.canonicalize().is_ok_and(|c| c == output_canonical) {
            return Err(CliError::Usage(format!(
                "{flag} {}: this is the input file {}; choose another output file",
                output.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

/// Writes `bytes` to `path` through a temporary file in the same folder, renamed into place, so
/// that a failed write never leaves half a file and an existing file is replaced whole, with
/// its permissions. A symbolic link is written through, to the file it names (the link stays);
/// a path that exists and is not a regular file (`/dev/stdout`, a pipe) is written directly.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let is_special = std::fs::metadata(path).is_ok_and(|m| !m.is_file());
    if is_special {
        return std::fs::write(path, bytes).map_err(|e| CliError::write(path, &e));
    }
    let target = link_target(path);
    let permissions = std::fs::metadata(&target).ok().map(|m| m.permissions());
    let temporary = temporary_path(&target);
    let written = std::fs::File::create(&temporary)
        .and_then(|mut file| {
            file.write_all(bytes)?;
            file.sync_all()
        })
        .and_then(|()| match permissions {
            Some(permissions) => std::fs::set_permissions(&temporary, permissions),
            None => Ok(()),
        })
        .and_then(|()| std::fs::rename(&temporary, &target));
    written.map_err(|e| {
        // The temporary file may not exist; nothing else to clean up.
        let _ = std::fs::remove_file(&temporary);
        CliError::write(path, &e)
    })
}

/// The file a symbolic link at `path` names, through every link of a chain (a renamed file
/// would replace the link itself); `path` itself when it is no link. A chain that ends
/// nowhere names the file it would create; one that loops (or is longer than 40 links, as
/// Linux allows) gives its last link, which the write then replaces.
fn link_target(path: &Path) -> PathBuf {
    let mut link = path.to_path_buf();
    for _ in 0..40 {
        if !link.is_symlink() {
            break;
        }
        match std::fs::read_link(&link) {
            // A relative target is relative to the link's folder.
            Ok(target) if target.is_relative() => link = link.with_file_name(target),
            Ok(target) => link = target,
            Err(_) => break,
        }
    }
    link
}

/// `dir/.name.apf-PID.tmp` beside `path`.
fn temporary_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".to_owned());
    let file = format!(".{name}.apf-{}.tmp", std::process::id());
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.join(file),
        _ => PathBuf::from(file),
    }
}

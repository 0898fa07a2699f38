//! Where the robot of a URDF comes from: the direct reader (`reader`) for
//! plain files, else urdf-rs, and the text urdf-rs is then given. Its parse
//! reads the XML twice, through two parsers, and allocates per token, so
//! it is spared the comments and the whitespace between tags
//! (a quarter of a commented, indented file's parse). Nothing it checks is
//! removed; if it fails, the file is parsed again as written, so its error
//! messages (which may give positions) read as they always did.

use std::ops::Range;
use std::path::Path;

use super::guard::Scan;
use super::sanitize::without;
use crate::error::UrdfError;

/// The robot of the scanned `text` without the elements marked in `cut`
/// (and everything inside them): read directly when the file is plain
/// (`reader`), else through urdf-rs.
pub(super) fn parse(
    text: &str,
    scan: &Scan,
    cut: &[bool],
    path: &Path,
) -> Result<urdf_rs::Robot, UrdfError> {
    match super::reader::read(text, scan, cut) {
        Some(robot) => Ok(robot),
        None => parse_urdf_rs(text, scan, cut, path),
    }
}

/// [`parse`] through urdf-rs alone.
pub(super) fn parse_urdf_rs(
    text: &str,
    scan: &Scan,
    cut: &[bool],
    path: &Path,
) -> Result<urdf_rs::Robot, UrdfError> {
    let elements = &scan.elements;
    let cuts: Vec<Range<usize>> = (0..elements.len())
        .filter(|&i| cut[i] && elements[i].parent.is_none_or(|p| !cut[p]))
        .map(|i| elements[i].range.clone())
        .collect();
    let mut lean = cuts.clone();
    lean.extend(scan.trivia.iter().filter(|r| droppable(text, r)).cloned());
    match read(&without(text, lean)) {
        Ok(robot) => Ok(robot),
        // A panic again would only print its message twice.
        Err(Failure::Panicked) => Err(Failure::Panicked.into_error(path)),
        Err(Failure::Rejected(_)) => parse_text(&without(text, cuts), path),
    }
}

/// Whether urdf-rs may be spared `range`: whitespace, or a well-formed
/// comment (one with "--" inside is malformed XML, the parser's to judge).
fn droppable(text: &str, range: &Range<usize>) -> bool {
    match text[range.clone()]
        .strip_prefix("<!--")
        .and_then(|c| c.strip_suffix("-->"))
    {
        Some(body) => !body.contains("--") && !body.ends_with('-'),
        None => true,
    }
}

/// Why urdf-rs gave no robot.
enum Failure {
    /// It panicked (contained).
    Panicked,
    /// Its own error message.
    Rejected(String),
}

impl Failure {
    fn into_error(self, path: &Path) -> UrdfError {
        let message = match self {
            Failure::Panicked => "the XML parser (urdf-rs) failed internally on this file".into(),
            Failure::Rejected(m) => m.split_whitespace().collect::<Vec<_>>().join(" "),
        };
        UrdfError::Parse {
            path: path.to_path_buf(),
            message,
        }
    }
}

/// urdf-rs's parse, with any panic inside it contained.
fn read(text: &str) -> Result<urdf_rs::Robot, Failure> {
    // Parse from a string we read ourselves: urdf-rs's file helpers expand
    // `package://` through ROS tools, which must never run from here.
    // The guard rejects every construct known to panic the parser; this
    // contains any that fuzzing has not found yet, as an input error.
    std::panic::catch_unwind(|| urdf_rs::read_from_string(text))
        .map_err(|_| Failure::Panicked)?
        .map_err(|e| Failure::Rejected(e.to_string()))
}

/// [`read`], its failure an error naming `path`.
pub(super) fn parse_text(text: &str, path: &Path) -> Result<urdf_rs::Robot, UrdfError> {
    read(text).map_err(|f| f.into_error(path))
}

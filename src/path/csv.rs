//! The path file: a header `x,y,z,qx,qy,qz,qw`, then one row per state with
//! the world pose of the robot's root link (position in metres, rotation as
//! a unit quaternion, scalar last).

use std::io::Write;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use thiserror::Error;

use crate::space::{State, StateSpace};

/// The header line of a path file.
pub const HEADER: &str = "x,y,z,qx,qy,qz,qw";

/// How far a row's quaternion may be from unit length and still be
/// normalised (CSV writers round; anything further is a wrong file).
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-6;

/// Why a path file cannot be read.
#[derive(Debug, Error)]
pub enum PathFileError {
    /// The file could not be read.
    #[error("{path}: cannot read file: {source}", path = .path.display())]
    Read {
        /// The path file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The first line is not the header `x,y,z,qx,qy,qz,qw`.
    #[error("{path}: line 1: expected header '{HEADER}', found '{found}'", path = .path.display())]
    Header {
        /// The path file.
        path: PathBuf,
        /// The first line as found (trimmed).
        found: String,
    },
    /// A row is not seven finite numbers with a (nearly) unit quaternion.
    #[error("{path}: line {line}: {message}", path = .path.display())]
    Row {
        /// The path file.
        path: PathBuf,
        /// The 1-based line of the row in the file.
        line: usize,
        /// What is wrong with the row.
        message: String,
    },
    /// The file has a header but no rows.
    #[error("{path}: no rows after the header", path = .path.display())]
    Empty {
        /// The path file.
        path: PathBuf,
    },
}

/// Writes `x,y,z,qx,qy,qz,qw` rows: the world pose of the robot's root link.
/// Each number is the shortest decimal that reads back as the same f64
/// (ryu's; small values in exponent form, e.g. `2.5e-5`), rows built in one
/// buffer: `fmt` on `dyn Write` cost as much as loading the models.
pub fn write_csv(out: &mut dyn Write, space: &StateSpace, states: &[State]) -> std::io::Result<()> {
    let mut text = String::with_capacity(HEADER.len() + 1 + states.len() * 7 * 22);
    text.push_str(HEADER);
    text.push('\n');
    let mut number = ryu::Buffer::new();
    for s in states {
        let pose = space.root_pose(s);
        let t = pose.translation.vector;
        let q = pose.rotation.quaternion().coords;
        for (k, v) in [t.x, t.y, t.z, q.x, q.y, q.z, q.w].into_iter().enumerate() {
            if k > 0 {
                text.push(',');
            }
            text.push_str(number.format(v));
        }
        text.push('\n');
    }
    out.write_all(text.as_bytes())
}

/// Reads a path file written by [`write_csv`] (or by hand, in the same
/// format) into states of `space`. Blank lines are skipped; quaternions
/// within `QUATERNION_NORM_TOLERANCE` of unit length are normalised.
pub fn read_csv(file: &Path, space: &StateSpace) -> Result<Vec<State>, PathFileError> {
    let text = std::fs::read_to_string(file).map_err(|source| PathFileError::Read {
        path: file.to_path_buf(),
        source,
    })?;
    parse(&text, space).map_err(|e| match e {
        Parse::Header(found) => PathFileError::Header {
            path: file.to_path_buf(),
            found,
        },
        Parse::Row(line, message) => PathFileError::Row {
            path: file.to_path_buf(),
            line,
            message,
        },
        Parse::Empty => PathFileError::Empty {
            path: file.to_path_buf(),
        },
    })
}

enum Parse {
    Header(String),
    Row(usize, String),
    Empty,
}

fn parse(text: &str, space: &StateSpace) -> Result<Vec<State>, Parse> {
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, l)| l.trim()).unwrap_or("");
    let fields: Vec<&str> = header.split(',').map(str::trim).collect();
    if fields.join(",") != HEADER {
        return Err(Parse::Header(header.chars().take(60).collect()));
    }
    let mut states = Vec::new();
    for (i, line) in lines {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        states.push(row(line, space).map_err(|m| Parse::Row(i + 1, m))?);
    }
    if states.is_empty() {
        return Err(Parse::Empty);
    }
    Ok(states)
}

fn row(line: &str, space: &StateSpace) -> Result<State, String> {
    let parts: Vec<&str> = line.split(',').map(str::trim).collect();
    if parts.len() != 7 {
        return Err(format!(
            "expected 7 comma-separated numbers (x,y,z,qx,qy,qz,qw), got {}",
            parts.len()
        ));
    }
    let mut v = [0.0; 7];
    for (k, (o, p)) in v.iter_mut().zip(&parts).enumerate() {
        *o = p
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("{}: '{p}' is not a finite number", column(k)))?;
    }
    let q = Quaternion::new(v[6], v[3], v[4], v[5]);
    let norm = q.norm();
    if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
        return Err(format!(
            "quaternion (qx,qy,qz,qw) has norm {norm}, not 1 (within {QUATERNION_NORM_TOLERANCE})"
        ));
    }
    let pose = Isometry3::from_parts(
        Translation3::new(v[0], v[1], v[2]),
        UnitQuaternion::new_normalize(q),
    );
    Ok(space.state_from_root_pose(&pose))
}

fn column(k: usize) -> &'static str {
    ["x", "y", "z", "qx", "qy", "qz", "qw"][k]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::Rotations;
    use nalgebra::{Point3, Vector3};

    fn space() -> StateSpace {
        let start = State {
            centre: Vector3::zeros(),
            rotation: UnitQuaternion::identity(),
            angles: [0.0; 3],
        };
        StateSpace::new(
            Point3::new(0.1, 0.0, 0.2),
            0.5,
            (Vector3::repeat(-1.0), Vector3::repeat(1.0)),
            [true; 3],
            Rotations::Full,
            start,
        )
    }

    #[test]
    fn written_paths_read_back_exactly() {
        let sp = space();
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(9);
        let states: Vec<State> = (0..20).map(|_| sp.sample(&mut rng)).collect();
        let dir = tempfile::tempdir().expect("temp dir");
        let file = dir.path().join("p.csv");
        let mut bytes = Vec::new();
        write_csv(&mut bytes, &sp, &states).expect("writes");
        std::fs::write(&file, bytes).expect("writes");
        let back = read_csv(&file, &sp).expect("reads");
        assert_eq!(back.len(), states.len());
        for (a, b) in states.iter().zip(&back) {
            assert!(sp.distance(a, b) < 1e-12);
        }
    }

    #[test]
    fn bad_rows_name_their_line_and_problem() {
        let sp = space();
        let err = |text: &str| match parse(text, &sp) {
            Err(Parse::Row(line, m)) => format!("{line}: {m}"),
            Err(Parse::Header(h)) => format!("header {h}"),
            Err(Parse::Empty) => "empty".into(),
            Ok(_) => "ok".into(),
        };
        assert_eq!(err("x,y,z\n"), "header x,y,z");
        assert_eq!(err("x,y,z,qx,qy,qz,qw\n\n"), "empty");
        assert!(
            err("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,0,0,0,1\n").starts_with("3: expected 7")
        );
        assert!(err("x,y,z,qx,qy,qz,qw\n0,0,nan,0,0,0,1\n").starts_with("2: z: 'nan'"));
        assert!(err("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1.1\n").contains("norm 1.1"));
        // Rounded quaternions are accepted and normalised.
        let ok = parse("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1.0000004\n", &sp);
        assert!(matches!(ok, Ok(v) if (v[0].rotation.quaternion().norm() - 1.0).abs() < 1e-15));
    }
}

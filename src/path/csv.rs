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
/// normalised: writers round (OMPL's `printAsMatrix` to six significant
/// digits, CAD exports often to four decimals, which leaves norms 1e-4
/// off); anything further is a wrong file, not rounding.
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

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
    /// The header (or, without one, the first row) does not say where the
    /// pose's coordinates are.
    #[error("{path}: line {line}: {message}", path = .path.display())]
    Header {
        /// The path file.
        path: PathBuf,
        /// The 1-based line of the header.
        line: usize,
        /// What is wrong with it.
        message: String,
    },
    /// A row does not have the header's fields, a pose coordinate is not a
    /// finite number, or a quaternion is not (nearly) unit length.
    #[error("{path}: line {line}: {message}", path = .path.display())]
    Row {
        /// The path file.
        path: PathBuf,
        /// The 1-based line of the row in the file.
        line: usize,
        /// What is wrong with the row.
        message: String,
    },
    /// The file has no rows (beside a header, blank lines and comments).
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

/// A path file as read: its states, where each came from, and how the
/// columns were understood.
#[derive(Debug, Clone, PartialEq)]
pub struct PathFile {
    /// One state per data row, in order.
    pub states: Vec<State>,
    /// The 1-based line of the file each state was read from (comments and
    /// blank lines are skipped, so rows and lines need not be in step).
    pub lines: Vec<usize>,
    /// The columns used, in the file's order of the pose's coordinates
    /// (e.g. `x,y,z,qx,qy,qz,qw`), and what was ignored.
    pub format: String,
}

/// Reads a path file into states of `space`: the format [`write_csv`]
/// writes, or what other tools write for the same poses (see
/// [`read_path_file`]).
pub fn read_csv(file: &Path, space: &StateSpace) -> Result<Vec<State>, PathFileError> {
    read_path_file(file, space).map(|p| p.states)
}

/// Reads a path file into states of `space`. Besides what [`write_csv`]
/// writes, it takes what other tools write for the same poses:
/// - the header's columns in any order, by name (case and surrounding
///   quotes aside); columns other than the pose's (a time, an index) are
///   ignored, and the rotation may be given as `qx,qy,qz,qw` (unit
///   quaternion, scalar named `qw`) or as `roll,pitch,yaw` (radians, URDF's
///   fixed-axis convention);
/// - fields separated by commas, semicolons, tabs or spaces (the header's
///   separator is the rows');
/// - no header at all, when the first row is seven numbers: then they are
///   `x y z qx qy qz qw`, the order OMPL's `printAsMatrix` writes an SE(3)
///   state in;
/// - a UTF-8 byte-order mark, blank lines, and `#` comment lines;
/// - quaternions rounded to a few digits: within
///   [`QUATERNION_NORM_TOLERANCE`] of unit length they are normalised, and
///   the normalised pose is the one certified.
pub fn read_path_file(file: &Path, space: &StateSpace) -> Result<PathFile, PathFileError> {
    let text = std::fs::read_to_string(file).map_err(|source| PathFileError::Read {
        path: file.to_path_buf(),
        source,
    })?;
    parse(&text, space).map_err(|e| e.into_error(file))
}

/// [`read_path_file`] of a file's text; errors name the file
/// `<text>`.
pub fn parse_path_text(text: &str, space: &StateSpace) -> Result<PathFile, PathFileError> {
    parse(text, space).map_err(|e| e.into_error(Path::new("<text>")))
}

enum Parse {
    Header(usize, String),
    Row(usize, String),
    Empty,
}

impl Parse {
    fn into_error(self, file: &Path) -> PathFileError {
        let path = file.to_path_buf();
        match self {
            Parse::Header(line, message) => PathFileError::Header {
                path,
                line,
                message,
            },
            Parse::Row(line, message) => PathFileError::Row {
                path,
                line,
                message,
            },
            Parse::Empty => PathFileError::Empty { path },
        }
    }
}

/// How a row's fields are separated.
#[derive(Clone, Copy)]
enum Separator {
    Char(char),
    Whitespace,
}

impl Separator {
    /// The separator of a header or first row: the first of comma,
    /// semicolon and tab it holds, else runs of spaces.
    fn of(line: &str) -> Separator {
        [',', ';', '\t']
            .into_iter()
            .find(|&c| line.contains(c))
            .map_or(Separator::Whitespace, Separator::Char)
    }

    fn split(self, line: &str) -> Vec<&str> {
        match self {
            Separator::Char(c) => line.split(c).map(str::trim).collect(),
            Separator::Whitespace => line.split_whitespace().collect(),
        }
    }
}

/// How the rotation is given.
#[derive(Clone, Copy)]
enum Rotation {
    /// Columns of qx, qy, qz, qw.
    Quaternion([usize; 4]),
    /// Columns of roll, pitch, yaw.
    Rpy([usize; 3]),
}

/// Which field of a row holds each coordinate of the pose.
struct Columns {
    separator: Separator,
    /// Fields a row must have.
    fields: usize,
    position: [usize; 3],
    rotation: Rotation,
}

const QUATERNION: [&str; 4] = ["qx", "qy", "qz", "qw"];
const RPY: [&str; 3] = ["roll", "pitch", "yaw"];

impl Columns {
    /// The headerless layout, OMPL's `printAsMatrix` order.
    fn headerless(separator: Separator) -> Columns {
        Columns {
            separator,
            fields: 7,
            position: [0, 1, 2],
            rotation: Rotation::Quaternion([3, 4, 5, 6]),
        }
    }

    /// The columns a header names; errors say what is missing or doubled.
    fn from_header(names: &[&str], separator: Separator) -> Result<Columns, String> {
        let names: Vec<String> = names
            .iter()
            .map(|n| {
                n.trim_matches(|c| c == '"' || c == '\'')
                    .trim()
                    .to_lowercase()
            })
            .collect();
        let find = |want: &str| -> Result<Option<usize>, String> {
            let mut at = names.iter().enumerate().filter(|(_, n)| *n == want);
            match (at.next(), at.next()) {
                (Some((i, _)), None) => Ok(Some(i)),
                (None, _) => Ok(None),
                (Some(_), Some(_)) => Err(format!("the column '{want}' is named twice")),
            }
        };
        let mut position = [0; 3];
        for (k, want) in ["x", "y", "z"].into_iter().enumerate() {
            position[k] = find(want)?.ok_or_else(|| format!("no column '{want}'"))?;
        }
        let quaternion = QUATERNION.map(find);
        let rpy = RPY.map(find);
        let some_of = |v: &[Result<Option<usize>, String>]| -> Result<Vec<usize>, String> {
            v.iter().filter_map(|r| r.clone().transpose()).collect()
        };
        let (q, r) = (some_of(&quaternion)?, some_of(&rpy)?);
        let rotation = match (q.len(), r.len()) {
            (4, 0) => Rotation::Quaternion([q[0], q[1], q[2], q[3]]),
            (0, 3) => Rotation::Rpy([r[0], r[1], r[2]]),
            (0, 0) => {
                return Err(
                    "no rotation columns: give qx,qy,qz,qw (unit quaternion) or roll,pitch,yaw (radians)"
                        .into(),
                );
            }
            (4, 3) => {
                return Err(
                    "both qx,qy,qz,qw and roll,pitch,yaw columns: keep one rotation".into(),
                );
            }
            _ => {
                let missing: Vec<&str> = QUATERNION
                    .iter()
                    .zip(&quaternion)
                    .chain(RPY.iter().zip(&rpy))
                    .filter(|(_, r)| matches!(r, Ok(None)))
                    .map(|(n, _)| *n)
                    .filter(|n| {
                        if q.is_empty() {
                            RPY.contains(n)
                        } else if r.is_empty() {
                            QUATERNION.contains(n)
                        } else {
                            true
                        }
                    })
                    .collect();
                return Err(format!(
                    "rotation columns incomplete: no {}",
                    missing.join(", ")
                ));
            }
        };
        Ok(Columns {
            separator,
            fields: names.len(),
            position,
            rotation,
        })
    }

    /// `x,y,z,qx,qy,qz,qw` or the like, in the file's order, and how many
    /// columns were ignored.
    fn describe(&self, header: bool) -> String {
        let mut used: Vec<(usize, &str)> = ["x", "y", "z"]
            .into_iter()
            .enumerate()
            .map(|(k, n)| (self.position[k], n))
            .collect();
        match self.rotation {
            Rotation::Quaternion(c) => used.extend(c.into_iter().zip(QUATERNION)),
            Rotation::Rpy(c) => used.extend(c.into_iter().zip(RPY)),
        }
        used.sort_unstable();
        let names: Vec<&str> = used.iter().map(|&(_, n)| n).collect();
        let mut s = names.join(",");
        if !header {
            s += " (no header: OMPL's printAsMatrix order)";
        }
        let ignored = self.fields - used.len();
        if ignored > 0 {
            s += &format!(
                ", {ignored} other column{} ignored",
                if ignored == 1 { "" } else { "s" }
            );
        }
        s
    }

    fn row(&self, line: &str, space: &StateSpace) -> Result<State, String> {
        let parts = self.separator.split(line);
        if parts.len() != self.fields {
            return Err(format!(
                "expected {} fields ({}), got {}",
                self.fields,
                self.describe(true),
                parts.len()
            ));
        }
        let number = |i: usize, name: &str| -> Result<f64, String> {
            let p = parts[i];
            p.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("{name}: '{p}' is not a finite number"))
        };
        let [x, y, z] = self.position;
        let translation = Translation3::new(number(x, "x")?, number(y, "y")?, number(z, "z")?);
        let rotation = match self.rotation {
            Rotation::Quaternion([qx, qy, qz, qw]) => {
                let q = Quaternion::new(
                    number(qw, "qw")?,
                    number(qx, "qx")?,
                    number(qy, "qy")?,
                    number(qz, "qz")?,
                );
                let norm = q.norm();
                if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
                    return Err(format!(
                        "quaternion (qx,qy,qz,qw) has norm {norm}, not 1 (within {QUATERNION_NORM_TOLERANCE})"
                    ));
                }
                UnitQuaternion::new_normalize(q)
            }
            Rotation::Rpy([r, p, yaw]) => UnitQuaternion::from_euler_angles(
                number(r, "roll")?,
                number(p, "pitch")?,
                number(yaw, "yaw")?,
            ),
        };
        Ok(space.state_from_root_pose(&Isometry3::from_parts(translation, rotation)))
    }
}

fn parse(text: &str, space: &StateSpace) -> Result<PathFile, Parse> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    // (1-based line, trimmed text) of every line that is not blank or a
    // comment.
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((first_line, first)) = lines.next() else {
        return Err(Parse::Header(
            1,
            format!(
                "nothing but blank lines and comments: expected a header such as '{HEADER}' and rows"
            ),
        ));
    };
    let separator = Separator::of(first);
    let fields = separator.split(first);
    let headerless = fields.iter().all(|f| f.parse::<f64>().is_ok());
    let (columns, mut rows) = if headerless {
        if fields.len() != 7 {
            return Err(Parse::Header(
                first_line,
                format!(
                    "no header, and {} numbers in the first row: without a header a row must be the 7 numbers x y z qx qy qz qw (OMPL's printAsMatrix order); otherwise name the columns in a header such as '{HEADER}'",
                    fields.len()
                ),
            ));
        }
        (Columns::headerless(separator), vec![(first_line, first)])
    } else {
        let columns = Columns::from_header(&fields, separator).map_err(|m| {
            let found: String = first.chars().take(60).collect();
            Parse::Header(
                first_line,
                format!("header '{found}': {m} (the planner writes '{HEADER}')"),
            )
        })?;
        (columns, Vec::new())
    };
    rows.extend(lines);
    let mut states = Vec::with_capacity(rows.len());
    let mut numbers = Vec::with_capacity(rows.len());
    for (n, line) in rows {
        states.push(columns.row(line, space).map_err(|m| Parse::Row(n, m))?);
        numbers.push(n);
    }
    if states.is_empty() {
        return Err(Parse::Empty);
    }
    Ok(PathFile {
        states,
        lines: numbers,
        format: columns.describe(!headerless),
    })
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

    /// The parse's error as "line: message", or the states' count.
    fn outcome(text: &str) -> String {
        match parse(text, &space()) {
            Err(Parse::Row(line, m)) | Err(Parse::Header(line, m)) => format!("{line}: {m}"),
            Err(Parse::Empty) => "empty".into(),
            Ok(p) => format!("{} rows", p.states.len()),
        }
    }

    #[test]
    fn bad_rows_name_their_line_and_problem() {
        let err = outcome;
        assert!(err("x,y,z\n").starts_with("1: header 'x,y,z': no rotation columns"));
        assert_eq!(err("x,y,z,qx,qy,qz,qw\n\n"), "empty");
        assert!(err("\n# nothing\n").starts_with("1: nothing but blank lines"));
        assert!(
            err("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,0,0,0,1\n").starts_with("3: expected 7")
        );
        assert!(err("x,y,z,qx,qy,qz,qw\n0,0,nan,0,0,0,1\n").starts_with("2: z: 'nan'"));
        assert!(err("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1.1\n").contains("norm 1.1"));
        // A comment and a blank line before a row: its own line is named.
        assert!(err("x,y,z,qx,qy,qz,qw\n# a\n\n0,0,0,0,0,0,2\n").starts_with("4: quaternion"));
        // Rounded quaternions are accepted and normalised.
        let ok = parse("x,y,z,qx,qy,qz,qw\n0,0,0,0.7071,0,0,0.7071\n", &space());
        assert!(
            matches!(ok, Ok(p) if (p.states[0].rotation.quaternion().norm() - 1.0).abs() < 1e-15)
        );
    }

    #[test]
    fn headers_say_what_is_missing_or_doubled() {
        let err = outcome;
        assert!(err("x,y,qx,qy,qz,qw\n").contains("no column 'z'"));
        assert!(err("x,y,z,x,qx,qy,qz,qw\n").contains("the column 'x' is named twice"));
        assert!(err("x,y,z,qx,qy,qw\n").contains("rotation columns incomplete: no qz"));
        assert!(err("x,y,z,roll,yaw\n").contains("rotation columns incomplete: no pitch"));
        assert!(
            err("x,y,z,qx,qy,qz,qw,roll,pitch,yaw\n")
                .contains("both qx,qy,qz,qw and roll,pitch,yaw")
        );
        // Headerless rows must be the seven numbers.
        assert!(err("0 0 0 0 0 0\n").starts_with("1: no header, and 6 numbers"));
    }

    /// The same three poses in the layouts other tools write read as the
    /// same states.
    #[test]
    fn other_tools_layouts_read_as_the_same_states() {
        let sp = space();
        let poses = [
            ([0.1, -0.2, 0.3], [0.3, -0.2, 1.1]),
            ([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
            ([-0.4, 0.5, 0.05], [-2.0, 1.2, 3.0]),
        ];
        let states: Vec<State> = poses
            .iter()
            .map(|(t, r)| sp.state_from_root_pose(&crate::math::pose_from_xyz_rpy(*t, *r)))
            .collect();
        let quat = |(t, r): &([f64; 3], [f64; 3])| {
            let q = UnitQuaternion::from_euler_angles(r[0], r[1], r[2]);
            let c = q.quaternion().coords;
            [t[0], t[1], t[2], c.x, c.y, c.z, c.w]
        };
        let join = |v: &[f64], sep: &str, digits: usize| {
            v.iter()
                .map(|x| format!("{x:.digits$}"))
                .collect::<Vec<_>>()
                .join(sep)
        };
        // OMPL's printAsMatrix: no header, spaces, a trailing space.
        let mut ompl = String::new();
        // A spreadsheet's: byte-order mark, semicolons, CRLF, a time column,
        // rpy, capitalised names.
        let mut sheet = String::from("\u{feff}Time;X;Y;Z;Roll;Pitch;Yaw\r\n");
        // A CAD tool's: a comment, scalar first, position last, four decimals.
        let mut cad =
            String::from("# exported\n\"qw\", \"qx\", \"qy\", \"qz\", \"x\", \"y\", \"z\"\n");
        for (i, p) in poses.iter().enumerate() {
            let q = quat(p);
            ompl += &(join(&q, " ", 9) + " \n");
            let mut row = vec![i as f64 * 0.5];
            row.extend(p.0.iter().chain(&p.1));
            sheet += &(join(&row, ";", 12) + "\r\n");
            cad += &(join(&[q[6], q[3], q[4], q[5], q[0], q[1], q[2]], ", ", 4) + "\n");
        }
        for (text, format, tolerance) in [
            (
                &ompl,
                "x,y,z,qx,qy,qz,qw (no header: OMPL's printAsMatrix order)",
                1e-8,
            ),
            (
                &sheet,
                "x,y,z,roll,pitch,yaw, 1 other column ignored",
                1e-10,
            ),
            (&cad, "qw,qx,qy,qz,x,y,z", 1e-3),
        ] {
            let Ok(p) = parse(text, &sp) else {
                panic!("{format}: not read")
            };
            assert_eq!(p.format, format);
            assert_eq!(p.states.len(), states.len());
            for (a, b) in states.iter().zip(&p.states) {
                assert!(
                    sp.distance(a, b) < tolerance,
                    "{format}: {}",
                    sp.distance(a, b)
                );
            }
        }
        let lines = |t: &str| parse(t, &sp).map(|p| p.lines).unwrap_or_default();
        assert_eq!(lines(&ompl), [1, 2, 3]);
        assert_eq!(lines(&cad), [3, 4, 5]);
    }
}

//! Pictures of a planning run: static figures (PNG + SVG), an animated GIF of
//! the part moving along its path, and a binary glTF scene with the motion as
//! an animation.
//!
//! Everything here draws from the plain data in [`scene`]; the renderer is a
//! small painter's-algorithm projector of our own (flat-shaded, translucent
//! faces sorted back to front) that hands 2-D polygons to `plotters`.

pub mod animate;
pub mod gltf;
mod mesh;
pub mod plot;
mod render;
pub mod scene;

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;
use std::sync::OnceLock;

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};

use self::scene::Scene;

pub use self::animate::write_gif;
pub use self::gltf::write_glb;
pub use self::plot::write_figures;

/// Everything that can go wrong while writing a picture. Each variant names
/// the file (or the link) it is about.
#[derive(Debug, thiserror::Error)]
pub enum VizError {
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{}: drawing failed: {message}", path.display())]
    Draw { path: PathBuf, message: String },
    #[error("{}: GIF encoding failed: {source}", path.display())]
    Gif {
        path: PathBuf,
        #[source]
        source: gif::EncodingError,
    },
    #[error("{}: glTF export failed: {message}", path.display())]
    Gltf { path: PathBuf, message: String },
    #[error("{}: the path has no poses", path.display())]
    EmptyPath { path: PathBuf },
    #[error(
        "link {link:?}: mesh geometry {filename:?} cannot be drawn (only box, cylinder and sphere are supported)"
    )]
    MeshUnsupported { link: String, filename: String },
}

/// The camera of a figure or animation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// Isometric view from the (+x, -y, +z) octant.
    Iso,
    /// Orthographic, looking along -x: y to the right, z up.
    Yz,
    /// Orthographic, looking down (-z): x to the right, y up.
    Xy,
}

impl View {
    /// All views, in the order of their names.
    pub const ALL: [View; 3] = [View::Iso, View::Yz, View::Xy];

    /// The name used on the command line and in file names.
    pub fn as_str(self) -> &'static str {
        match self {
            View::Iso => "iso",
            View::Yz => "yz",
            View::Xy => "xy",
        }
    }
}

impl fmt::Display for View {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A view name that is none of `iso`, `yz`, `xy`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown view {0:?}: expected one of iso, yz, xy")]
pub struct ParseViewError(pub String);

impl FromStr for View {
    type Err = ParseViewError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        View::ALL
            .into_iter()
            .find(|v| v.as_str().eq_ignore_ascii_case(t))
            .ok_or_else(|| ParseViewError(s.to_string()))
    }
}

/// Text shown on every picture.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FigureInfo {
    /// Title line, e.g. "rrt-connect, seed 7, 23 ms, path 0.61 m".
    pub title: String,
}

/// The bundled font (DejaVu Sans, see assets/DejaVuSans-LICENSE.txt).
static FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Registers the bundled font with plotters once per process, as
/// "sans-serif". Text drawn before this fails.
pub(crate) fn ensure_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(
                "sans-serif",
                plotters::style::FontStyle::Normal,
                FONT_BYTES,
            )
            .map_err(|_| "the bundled DejaVuSans.ttf could not be loaded".to_string())
        })
        .clone()
}

/// Cumulative arc length along the poses: centre travel plus the rotation
/// angle times the part's radius about its centre, so that turning on the
/// spot still counts as motion. `result[i]` is the length up to pose `i`.
pub(crate) fn arc_lengths(scene: &Scene, poses: &[Isometry3<f64>]) -> Vec<f64> {
    let radius = mesh::robot_radius(scene);
    let mut acc = 0.0;
    let mut out = Vec::with_capacity(poses.len());
    for (i, p) in poses.iter().enumerate() {
        if i > 0 {
            let q = &poses[i - 1];
            let travel = (p * scene.robot_centre - q * scene.robot_centre).norm();
            let turn = q.rotation.angle_to(&p.rotation);
            acc += travel + radius * turn;
        }
        out.push(acc);
    }
    out
}

/// The pose at arc length `s` (clamped), interpolating between neighbouring
/// path poses: the part's centre moves on a straight line and the rotation is
/// slerped about the centre. `poses` must not be empty.
pub(crate) fn pose_at(
    scene: &Scene,
    poses: &[Isometry3<f64>],
    cum: &[f64],
    s: f64,
) -> Isometry3<f64> {
    let n = poses.len().min(cum.len());
    if n == 0 {
        return Isometry3::identity();
    }
    let total = cum[n - 1];
    if n == 1 || s.is_nan() || s <= 0.0 {
        return poses[0];
    }
    if s >= total {
        return poses[n - 1];
    }
    // First index with cum > s; s lies in the segment before it.
    let j = cum[..n].partition_point(|&c| c <= s).clamp(1, n - 1);
    let (a, b) = (&poses[j - 1], &poses[j]);
    let len = cum[j] - cum[j - 1];
    let t = if len > 0.0 {
        ((s - cum[j - 1]) / len).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let ca = a * scene.robot_centre;
    let cb = b * scene.robot_centre;
    let c: Point3<f64> = ca + (cb - ca) * t;
    let rot: UnitQuaternion<f64> = a
        .rotation
        .try_slerp(&b.rotation, t, 1e-9)
        .unwrap_or(if t < 0.5 { a.rotation } else { b.rotation });
    let trans = c - rot * scene.robot_centre;
    Isometry3::from_parts(Translation3::from(trans), rot)
}

#[cfg(test)]
pub(crate) mod test_scene {
    //! A small synthetic gearbox: an open-topped case of five plates, a
    //! countershaft gear inside it, and a two-cylinder part lifted out of the
    //! case while it turns.

    use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

    use super::scene::{PathView, Scene, SceneShape, SearchView, TreeView};
    use crate::geometry::Geometry;

    fn plate(link: &str, size: [f64; 3], at: [f64; 3]) -> SceneShape {
        SceneShape {
            link: link.to_string(),
            geometry: Geometry::Box {
                size: Vector3::new(size[0], size[1], size[2]),
            },
            pose: Isometry3::translation(at[0], at[1], at[2]),
        }
    }

    pub fn scene() -> Scene {
        let t = 0.01;
        let world = vec![
            plate("case_bottom", [0.30, 0.20, t], [0.0, 0.0, t / 2.0]),
            plate("case_wall_xmin", [t, 0.20, 0.15], [-0.15, 0.0, 0.075]),
            plate("case_wall_xmax", [t, 0.20, 0.15], [0.15, 0.0, 0.075]),
            plate("case_wall_ymin", [0.30, t, 0.15], [0.0, -0.10, 0.075]),
            plate("case_wall_ymax", [0.30, t, 0.15], [0.0, 0.10, 0.075]),
            SceneShape {
                link: "countershaft_gear_2".to_string(),
                geometry: Geometry::Cylinder {
                    radius: 0.04,
                    length: 0.03,
                },
                // Axis along world x.
                pose: Isometry3::from_parts(
                    Translation3::new(0.03, 0.045, 0.06),
                    UnitQuaternion::from_axis_angle(
                        &Vector3::y_axis(),
                        std::f64::consts::FRAC_PI_2,
                    ),
                ),
            },
        ];
        // Part: a shaft along root x with a gear on it; root frame at the
        // shaft's middle.
        let x_axis =
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2);
        let robot = vec![
            SceneShape {
                link: "input_shaft".to_string(),
                geometry: Geometry::Cylinder {
                    radius: 0.012,
                    length: 0.24,
                },
                pose: Isometry3::from_parts(Translation3::identity(), x_axis),
            },
            SceneShape {
                link: "input_gear".to_string(),
                geometry: Geometry::Cylinder {
                    radius: 0.035,
                    length: 0.025,
                },
                pose: Isometry3::from_parts(Translation3::new(-0.03, 0.0, 0.0), x_axis),
            },
        ];
        Scene {
            world,
            robot,
            robot_root: "part_root".to_string(),
            robot_centre: Point3::new(-0.01, 0.0, 0.0),
        }
    }

    /// 20 poses: the part starts in the case at z = 6 cm and rises to
    /// z = 30 cm, turning 60 degrees about z and 30 degrees about x.
    pub fn path() -> PathView {
        let n = 20;
        let poses = (0..n)
            .map(|i| {
                let s = i as f64 / (n - 1) as f64;
                let rot = UnitQuaternion::from_euler_angles(
                    s * std::f64::consts::FRAC_PI_6,
                    0.0,
                    s * std::f64::consts::FRAC_PI_3,
                );
                Isometry3::from_parts(
                    Translation3::new(-0.02 + 0.05 * s, -0.045 + 0.03 * s, 0.06 + 0.24 * s),
                    rot,
                )
            })
            .collect();
        PathView { poses }
    }

    fn tree(from: Point3<f64>, step: Vector3<f64>, n: usize) -> TreeView {
        let mut centres = Vec::new();
        let mut parents = Vec::new();
        for i in 0..n {
            let wiggle = Vector3::new(
                0.02 * ((i as f64) * 1.7).sin(),
                0.02 * ((i as f64) * 2.3).cos(),
                0.0,
            );
            centres.push(from + step * i as f64 + wiggle);
            parents.push(if i == 0 { None } else { Some((i - 1) / 2) });
        }
        TreeView { centres, parents }
    }

    pub fn search() -> SearchView {
        let trees = vec![
            tree(
                Point3::new(-0.03, -0.045, 0.06),
                Vector3::new(0.004, 0.002, 0.009),
                15,
            ),
            tree(
                Point3::new(0.02, -0.015, 0.30),
                Vector3::new(-0.003, 0.001, -0.008),
                12,
            ),
        ];
        let samples = (0..30)
            .map(|i| {
                let f = i as f64;
                Point3::new(
                    0.14 * (f * 0.77).sin(),
                    0.09 * (f * 1.31).cos(),
                    0.02 + 0.3 * (0.5 + 0.5 * (f * 0.53).sin()),
                )
            })
            .collect();
        SearchView { trees, samples }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn view_parses() {
        assert_eq!("iso".parse::<View>(), Ok(View::Iso));
        assert_eq!("YZ".parse::<View>(), Ok(View::Yz));
        assert_eq!(" xy ".parse::<View>(), Ok(View::Xy));
        assert!("zx".parse::<View>().is_err());
        for v in View::ALL {
            assert_eq!(v.to_string().parse::<View>(), Ok(v));
        }
    }

    #[test]
    fn arc_length_resampling_hits_the_ends() {
        let scene = test_scene::scene();
        let path = test_scene::path();
        let cum = arc_lengths(&scene, &path.poses);
        let total = *cum.last().unwrap_or(&0.0);
        assert!(total > 0.24, "total {total}");
        assert!(cum.windows(2).all(|w| w[1] >= w[0]));
        let first = pose_at(&scene, &path.poses, &cum, 0.0);
        let last = pose_at(&scene, &path.poses, &cum, total);
        assert!((first.translation.vector - path.poses[0].translation.vector).norm() < 1e-12);
        assert!((last.translation.vector - path.poses[19].translation.vector).norm() < 1e-12);
        // Midway the centre is between the neighbouring poses' centres.
        let mid = pose_at(&scene, &path.poses, &cum, total / 2.0) * scene.robot_centre;
        assert!(mid.z > 0.1 && mid.z < 0.25, "{mid}");
    }
}

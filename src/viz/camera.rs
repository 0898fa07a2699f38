//! Where a picture is seen from: the three named views, the orthographic
//! camera each of them stands for, the map from its projected millimetres to
//! pixels, and the fixed light of the flat shading.

use std::fmt;
use std::str::FromStr;

use nalgebra::{Point3, Vector3};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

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

/// An orthographic camera: world point to projected millimetres (u right,
/// v up) and a depth that grows away from the viewer.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Camera {
    pub right: Vector3<f64>,
    pub up: Vector3<f64>,
    pub fwd: Vector3<f64>,
}

impl Camera {
    pub fn new(view: View) -> Camera {
        match view {
            View::Iso => {
                // Looking from the (+x, -y, +z) octant towards the origin,
                // world z up on screen.
                let fwd = -Vector3::new(1.0, -1.0, 1.0).normalize();
                let right = fwd.cross(&Vector3::z()).normalize();
                let up = right.cross(&fwd);
                Camera { right, up, fwd }
            }
            View::Yz => Camera {
                right: Vector3::y(),
                up: Vector3::z(),
                fwd: -Vector3::x(),
            },
            View::Xy => Camera {
                right: Vector3::x(),
                up: Vector3::y(),
                fwd: -Vector3::z(),
            },
        }
    }

    /// Projected position in millimetres.
    pub fn uv(&self, p: &Point3<f64>) -> (f64, f64) {
        (
            1000.0 * self.right.dot(&p.coords),
            1000.0 * self.up.dot(&p.coords),
        )
    }

    pub fn depth(&self, p: &Point3<f64>) -> f64 {
        self.fwd.dot(&p.coords)
    }
}

/// Direction towards the light (world frame): from above and +x, a little
/// from -y, so the three box faces the iso view shows differ clearly and
/// the faces the yz view looks at are still well lit.
pub(crate) fn light_dir() -> Vector3<f64> {
    Vector3::new(0.7, -0.35, 0.85).normalize()
}

/// Share of a face's brightness that does not depend on the light.
pub(crate) const AMBIENT: f64 = 0.4;

/// Chart coordinates (projected mm) to sub-pixel backend coordinates.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PixelMap {
    x: (f64, f64),
    y: (f64, f64),
    u: (f64, f64),
    v: (f64, f64),
}

impl PixelMap {
    /// `u` and `v`: the projected ranges the plotting area of `chart` shows.
    pub fn new<DB: DrawingBackend>(
        chart: &ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
        u: (f64, f64),
        v: (f64, f64),
    ) -> PixelMap {
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        PixelMap {
            x: (f64::from(xr.start), f64::from(xr.end)),
            // Screen y grows downwards.
            y: (f64::from(yr.end), f64::from(yr.start)),
            u,
            v,
        }
    }

    pub fn map(&self, (u, v): (f64, f64)) -> (f64, f64) {
        let f = |t: f64, (t0, t1): (f64, f64), (p0, p1): (f64, f64)| {
            if t1 == t0 {
                p0
            } else {
                p0 + (t - t0) / (t1 - t0) * (p1 - p0)
            }
        };
        (f(u, self.u, self.x), f(v, self.v, self.y))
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
    fn cameras_are_right_handed() {
        for v in View::ALL {
            let c = Camera::new(v);
            assert!((c.right.cross(&c.up) + c.fwd).norm() < 1e-12, "{v}");
        }
        let yz = Camera::new(View::Yz);
        assert_eq!(yz.uv(&Point3::new(5.0, 0.001, 0.002)), (1.0, 2.0));
    }
}

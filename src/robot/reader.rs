//! A direct reader of plain URDF from the guard's scan, for speed: urdf-rs
//! parses the text twice through two XML parsers and allocates per token,
//! which was most of a small problem's whole run (2 ms of the SM-465's
//! load). The scan already holds every element and attribute, so the robot
//! is filled in from it directly.
//!
//! It reads only files whose meaning under urdf-rs is plain, and answers
//! `None` for anything else (entities or line breaks in attribute values,
//! namespaced names, `quat_xyzw`, text, DOCTYPEs, unknown or repeated
//! children, a missing required value), which then goes to urdf-rs as
//! before. What it does read, it reads as urdf-rs does: the same defaults,
//! the same number parsing, visuals and collisions in file order.
//! `fuzzing::urdf_text` checks the two agree on every input it is given.

use urdf_rs::{
    Axis, Calibration, Collision, Color, Dynamics, Geometry, Inertia, Inertial, Joint, JointLimit,
    JointType, Link, LinkName, Mass, Material, Mimic, Pose, Robot, SafetyController, Texture, Vec3,
    Vec4, Visual,
};

use super::guard::{Element, Scan, children};

/// The robot of a scanned file without the elements `cut`, when every part
/// of it is plain (see the module documentation).
pub(super) fn read(text: &str, scan: &Scan, cut: &[bool]) -> Option<Robot> {
    // urdf-rs fails a file on any XML error, even inside elements it then
    // drops; the guard's scan is not a full XML check, roxmltree's parse
    // is (about 5 % of urdf-rs's time).
    if scan.other_content || roxmltree::Document::parse(text).is_err() {
        return None;
    }
    let r = Reader {
        el: &scan.elements,
        kids: children(&scan.elements, cut),
    };
    r.robot()
}

struct Reader<'a> {
    el: &'a [Element],
    kids: Vec<Vec<usize>>,
}

impl Reader<'_> {
    /// Element `i`, when its attributes are plain and none of them is named
    /// like one of `fields` (which urdf-rs would read as that field).
    fn plain(&self, i: usize, fields: &[&str]) -> Option<&Element> {
        let e = &self.el[i];
        if e.has_text || !simple_name(&e.name) {
            return None;
        }
        for (a, v) in e.attrs() {
            let declaration = a == "xmlns" || a.strip_prefix("xmlns:").is_some_and(simple_name);
            if !(simple_name(a) || declaration) || fields.contains(&a) || !plain_value(v) {
                return None;
            }
        }
        Some(e)
    }

    /// The children of `i`, each named one of `known`, none of them twice
    /// unless `repeated` allows it.
    fn kids_of(&self, i: usize, known: &[&str], repeated: &[&str]) -> Option<&[usize]> {
        let kids = &self.kids[i];
        for (k, &c) in kids.iter().enumerate() {
            let name = self.el[c].name.as_str();
            if !known.contains(&name) {
                return None;
            }
            let again = kids[..k].iter().any(|&o| self.el[o].name == name);
            if again && !repeated.contains(&name) {
                return None;
            }
        }
        Some(kids)
    }

    fn child(&self, kids: &[usize], name: &str) -> Option<usize> {
        kids.iter().copied().find(|&c| self.el[c].name == name)
    }

    /// A leaf element: plain, no children.
    fn leaf(&self, i: usize) -> Option<&Element> {
        let e = self.plain(i, &[])?;
        self.kids[i].is_empty().then_some(e)
    }

    fn robot(&self) -> Option<Robot> {
        const TOP: [&str; 3] = ["link", "joint", "material"];
        let root = self.plain(0, &TOP)?;
        // urdf-rs keeps links, joints and materials of the root and drops
        // every other child; namespaced ones it would match by local name.
        let kids = &self.kids[0];
        if kids.iter().any(|&c| !simple_name(&self.el[c].name)) {
            return None;
        }
        let of = |name: &'static str| {
            kids.iter()
                .copied()
                .filter(move |&c| self.el[c].name == name)
        };
        Some(Robot {
            name: root.attr("name").unwrap_or("").to_string(),
            links: of("link").map(|c| self.link(c)).collect::<Option<_>>()?,
            joints: of("joint").map(|c| self.joint(c)).collect::<Option<_>>()?,
            materials: of("material")
                .map(|c| self.material(c))
                .collect::<Option<_>>()?,
        })
    }

    fn link(&self, i: usize) -> Option<Link> {
        let e = self.plain(i, &["inertial", "visual", "collision"])?;
        let kids = &self.kids[i];
        // urdf-rs keeps these three and drops the rest; visuals must not
        // be split by an inertial (its reader wants each list in one run).
        if kids.iter().any(|&c| !simple_name(&self.el[c].name)) {
            return None;
        }
        let firsts: Vec<&str> = kids
            .iter()
            .map(|&c| self.el[c].name.as_str())
            .filter(|n| *n == "visual" || *n == "inertial")
            .collect();
        let runs = firsts.windows(2).filter(|w| w[0] != w[1]).count();
        let inertials = firsts.iter().filter(|n| **n == "inertial").count();
        if inertials > 1 || (inertials == 1 && runs > 1) {
            return None;
        }
        let of = |name: &'static str| {
            kids.iter()
                .copied()
                .filter(move |&c| self.el[c].name == name)
        };
        Some(Link {
            name: e.attr("name")?.to_string(),
            inertial: match of("inertial").next() {
                Some(c) => self.inertial(c)?,
                None => Inertial::default(),
            },
            visual: of("visual")
                .map(|c| self.visual(c))
                .collect::<Option<_>>()?,
            collision: of("collision")
                .map(|c| self.collision(c))
                .collect::<Option<_>>()?,
        })
    }

    fn inertial(&self, i: usize) -> Option<Inertial> {
        const FIELDS: [&str; 3] = ["origin", "mass", "inertia"];
        self.plain(i, &FIELDS)?;
        let kids = self.kids_of(i, &FIELDS, &[])?;
        let inertia = self.leaf(self.child(kids, "inertia")?)?;
        let f = |a: &str| inertia.attr(a).and_then(number);
        Some(Inertial {
            origin: self.origin_in(kids)?,
            mass: Mass {
                value: number(self.leaf(self.child(kids, "mass")?)?.attr("value")?)?,
            },
            inertia: Inertia {
                ixx: f("ixx")?,
                ixy: f("ixy")?,
                ixz: f("ixz")?,
                iyy: f("iyy")?,
                iyz: f("iyz")?,
                izz: f("izz")?,
            },
        })
    }

    fn visual(&self, i: usize) -> Option<Visual> {
        const FIELDS: [&str; 3] = ["origin", "geometry", "material"];
        let e = self.plain(i, &FIELDS)?;
        let kids = self.kids_of(i, &FIELDS, &[])?;
        Some(Visual {
            name: e.attr("name").map(str::to_string),
            origin: self.origin_in(kids)?,
            geometry: self.geometry(self.child(kids, "geometry")?)?,
            material: match self.child(kids, "material") {
                Some(m) => Some(self.material(m)?),
                None => None,
            },
        })
    }

    fn collision(&self, i: usize) -> Option<Collision> {
        const FIELDS: [&str; 2] = ["origin", "geometry"];
        let e = self.plain(i, &FIELDS)?;
        // Exporters give collisions materials too; urdf-rs skips them.
        let kids = self.kids_of(i, &["origin", "geometry", "material"], &["material"])?;
        Some(Collision {
            name: e.attr("name").map(str::to_string),
            origin: self.origin_in(kids)?,
            geometry: self.geometry(self.child(kids, "geometry")?)?,
        })
    }

    /// The `<origin>` among `kids`, or the identity when there is none.
    fn origin_in(&self, kids: &[usize]) -> Option<Pose> {
        let Some(o) = self.child(kids, "origin") else {
            return Some(Pose::default());
        };
        let e = self.leaf(o)?;
        if e.attr("quat_xyzw").is_some() {
            return None;
        }
        let v = |a: &str| match e.attr(a) {
            Some(s) => vec3(s),
            None => Some(Vec3::default()),
        };
        Some(Pose {
            xyz: v("xyz")?,
            rpy: v("rpy")?,
        })
    }

    fn geometry(&self, i: usize) -> Option<Geometry> {
        const SHAPES: [&str; 5] = ["box", "cylinder", "capsule", "sphere", "mesh"];
        self.plain(i, &SHAPES)?;
        let [s] = self.kids[i][..] else {
            return None;
        };
        let e = self.leaf(s)?;
        let f = |a: &str| e.attr(a).and_then(number);
        Some(match e.name.as_str() {
            "box" => Geometry::Box {
                size: vec3(e.attr("size")?)?,
            },
            "cylinder" => Geometry::Cylinder {
                radius: f("radius")?,
                length: f("length")?,
            },
            "capsule" => Geometry::Capsule {
                radius: f("radius")?,
                length: f("length")?,
            },
            "sphere" => Geometry::Sphere {
                radius: f("radius")?,
            },
            "mesh" => Geometry::Mesh {
                filename: e.attr("filename")?.to_string(),
                scale: match e.attr("scale") {
                    Some(s) => Some(vec3(s)?),
                    None => None,
                },
            },
            _ => return None,
        })
    }

    fn material(&self, i: usize) -> Option<Material> {
        const FIELDS: [&str; 2] = ["color", "texture"];
        let e = self.plain(i, &FIELDS)?;
        let kids = self.kids_of(i, &FIELDS, &[])?;
        Some(Material {
            name: e.attr("name")?.to_string(),
            color: match self.child(kids, "color") {
                Some(c) => Some(Color {
                    rgba: vec4(self.leaf(c)?.attr("rgba")?)?,
                }),
                None => None,
            },
            texture: match self.child(kids, "texture") {
                Some(t) => Some(Texture {
                    filename: self.leaf(t)?.attr("filename")?.to_string(),
                }),
                None => None,
            },
        })
    }

    fn joint(&self, i: usize) -> Option<Joint> {
        const FIELDS: [&str; 9] = [
            "origin",
            "parent",
            "child",
            "axis",
            "limit",
            "calibration",
            "dynamics",
            "mimic",
            "safety_controller",
        ];
        let e = self.plain(i, &FIELDS)?;
        let kids = self.kids_of(i, &FIELDS, &[])?;
        // An absent optional value is its default; a present one must read.
        let leaf = |name: &str| match self.child(kids, name) {
            Some(c) => self.leaf(c).map(Some),
            None => Some(None),
        };
        let or = |e: &Element, a: &str, default: f64| match e.attr(a) {
            Some(s) => number(s),
            None => Some(default),
        };
        let opt = |e: &Element, a: &str| match e.attr(a) {
            Some(s) => number(s).map(Some),
            None => Some(None),
        };
        let link = |name: &str| -> Option<LinkName> {
            Some(LinkName {
                link: self
                    .leaf(self.child(kids, name)?)?
                    .attr("link")?
                    .to_string(),
            })
        };
        Some(Joint {
            name: e.attr("name")?.to_string(),
            joint_type: joint_type(e.attr("type")?)?,
            origin: self.origin_in(kids)?,
            parent: link("parent")?,
            child: link("child")?,
            axis: match leaf("axis")? {
                Some(a) => Axis {
                    xyz: vec3(a.attr("xyz")?)?,
                },
                None => Axis::default(),
            },
            limit: match leaf("limit")? {
                Some(l) => JointLimit {
                    lower: or(l, "lower", 0.0)?,
                    upper: or(l, "upper", 0.0)?,
                    effort: or(l, "effort", 0.0)?,
                    velocity: number(l.attr("velocity")?)?,
                },
                None => JointLimit::default(),
            },
            calibration: match leaf("calibration")? {
                Some(c) => Some(Calibration {
                    rising: opt(c, "rising")?,
                    falling: opt(c, "falling")?,
                }),
                None => None,
            },
            dynamics: match leaf("dynamics")? {
                Some(d) => Some(Dynamics {
                    damping: or(d, "damping", 0.0)?,
                    friction: or(d, "friction", 0.0)?,
                }),
                None => None,
            },
            mimic: match leaf("mimic")? {
                Some(m) => Some(Mimic {
                    joint: m.attr("joint")?.to_string(),
                    multiplier: opt(m, "multiplier")?,
                    offset: opt(m, "offset")?,
                }),
                None => None,
            },
            safety_controller: match leaf("safety_controller")? {
                Some(s) => Some(SafetyController {
                    soft_lower_limit: or(s, "soft_lower_limit", 0.0)?,
                    soft_upper_limit: or(s, "soft_upper_limit", 0.0)?,
                    k_position: or(s, "k_position", 0.0)?,
                    k_velocity: number(s.attr("k_velocity")?)?,
                }),
                None => None,
            },
        })
    }
}

/// A name of ASCII letters, digits, '_', '-' and '.', not starting with a
/// digit, '-' or '.': one every XML parser reads alike (no namespace
/// prefix, which urdf-rs would strip).
fn simple_name(n: &str) -> bool {
    let mut bytes = n.bytes();
    bytes
        .next()
        .is_some_and(|b| b.is_ascii_alphabetic() || b == b'_')
        && bytes.all(|b| b.is_ascii_alphanumeric() || matches!(b, b'_' | b'-' | b'.'))
}

/// An attribute value every XML parser reads as written: no entity
/// references, no characters XML forbids or normalises (controls, line
/// breaks, tabs, '<', U+FFFE and U+FFFF).
fn plain_value(v: &str) -> bool {
    !v.chars()
        .any(|c| c < ' ' || matches!(c, '&' | '<' | '\u{FFFE}' | '\u{FFFF}'))
}

fn joint_type(s: &str) -> Option<JointType> {
    Some(match s {
        "revolute" => JointType::Revolute,
        "continuous" => JointType::Continuous,
        "prismatic" => JointType::Prismatic,
        "fixed" => JointType::Fixed,
        "floating" => JointType::Floating,
        "planar" => JointType::Planar,
        "spherical" => JointType::Spherical,
        _ => return None,
    })
}

/// One number, as urdf-rs reads it (surrounding whitespace allowed).
fn number(s: &str) -> Option<f64> {
    s.trim().parse().ok()
}

/// Whitespace-separated numbers as urdf-rs reads vectors: the words that
/// parse, which must be exactly `N`.
fn numbers<const N: usize>(s: &str) -> Option<[f64; N]> {
    let mut out = [0.0; N];
    let mut n = 0;
    for v in s.split_whitespace().filter_map(|w| w.parse::<f64>().ok()) {
        *out.get_mut(n)? = v;
        n += 1;
    }
    (n == N).then_some(out)
}

fn vec3(s: &str) -> Option<Vec3> {
    numbers::<3>(s).map(Vec3)
}

fn vec4(s: &str) -> Option<Vec4> {
    numbers::<4>(s).map(Vec4)
}

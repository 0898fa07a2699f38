//! Writes the SM-465 as triangle meshes: one binary STL per collision shape
//! of urdf/mainshaft.urdf and urdf/case.urdf, and copies of both URDFs whose
//! collision geometry refers to those files (visuals stay primitives).
//!
//! cargo run --release --example sm465_meshes [-- OUT_DIR [TOLERANCE_M]]
//!
//! Defaults: urdf/mesh, 1e-5 m. Cylinders are circumscribed polygons with
//! vertices at most TOLERANCE outside the true circle (flats touching it),
//! so every mesh contains its primitive and a path free for the meshes is
//! free for the primitives. Each round surface can move in by at most
//! TOLERANCE, so the 0.5 mm gap between mainshaft cylinder 3 and
//! countershaft gear 4 shrinks to no less than 0.5 − 2 × 0.01 = 0.48 mm
//! (tests/sm465_meshes.rs measures it on the written files).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use rrt_planner::mesh::TriangleMesh;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::tessellate::{Fit, geometry_mesh};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = PathBuf::from(args.next().unwrap_or_else(|| "urdf/mesh".into()));
    let tolerance: f64 = match args.next() {
        Some(t) => t.parse().map_err(|e| format!("tolerance '{t}': {e}"))?,
        None => 1e-5,
    };
    if tolerance.is_nan() || tolerance <= 0.0 {
        return Err(format!("tolerance must be positive, got {tolerance}").into());
    }
    let mut total = 0;
    for (urdf, name) in [
        ("urdf/mainshaft.urdf", "mainshaft"),
        ("urdf/case.urdf", "case"),
    ] {
        total += convert(Path::new(urdf), &out, name, tolerance)?;
    }
    println!("{total} triangles in {}", out.display());
    Ok(())
}

/// Writes `out/NAME/LINK_K.stl` for each collision element and
/// `out/NAME_mesh.urdf`; returns the triangle count.
fn convert(
    urdf: &Path,
    out: &Path,
    name: &str,
    tol: f64,
) -> Result<usize, Box<dyn std::error::Error>> {
    let tree = RigidBodyTree::from_urdf_file(urdf)?;
    let text = std::fs::read_to_string(urdf)?;
    std::fs::create_dir_all(out.join(name))?;
    let mut count = 0;
    let mut files = Vec::new();
    for (k, spec) in tree.collisions().iter().enumerate() {
        let link = &tree.bodies()[spec.body].name;
        let mesh = geometry_mesh(&spec.geometry, tol, Fit::Circumscribed)
            .ok_or_else(|| format!("{}: link '{link}' is already a mesh", urdf.display()))?;
        let nth = tree.collisions()[..k]
            .iter()
            .filter(|s| s.body == spec.body)
            .count();
        let file = format!("{name}/{link}_{nth}.stl");
        std::fs::write(out.join(&file), binary_stl(&mesh, &file))?;
        count += mesh.triangles.len();
        files.push((link.clone(), nth, file));
    }
    let rewritten = rewrite_collisions(&text, &files, tol)?;
    std::fs::write(out.join(format!("{name}_mesh.urdf")), rewritten)?;
    println!(
        "{}: {} shapes, {count} triangles",
        urdf.display(),
        files.len()
    );
    Ok(count)
}

/// The URDF text with each `<collision>`'s `<geometry>` replaced by a
/// `<mesh>` of its file, found by (link, index within the link).
fn rewrite_collisions(
    text: &str,
    files: &[(String, usize, String)],
    tol: f64,
) -> Result<String, String> {
    let mut out = String::with_capacity(text.len());
    let (mut rest, mut link, mut nth) = (text, String::new(), 0);
    let note = format!(
        "<!-- Collision meshes written by examples/sm465_meshes.rs: cylinders as polygons \
         circumscribed with vertices at most {tol} m outside the circle. -->\n"
    );
    let mut noted = false;
    loop {
        let next_link = rest.find("<link name=\"");
        let next_coll = rest.find("<collision>");
        match (next_link, next_coll) {
            (Some(l), c) if c.is_none_or(|c| l < c) => {
                let start = l + "<link name=\"".len();
                let end = rest[start..].find('"').ok_or("unterminated link name")? + start;
                link = rest[start..end].to_string();
                nth = 0;
                out.push_str(&rest[..end]);
                rest = &rest[end..];
            }
            (_, Some(c)) => {
                let g0 = rest[c..]
                    .find("<geometry>")
                    .ok_or("collision without geometry")?
                    + c;
                let g1 = rest[g0..]
                    .find("</geometry>")
                    .ok_or("unterminated geometry")?
                    + g0;
                let (_, _, file) = files
                    .iter()
                    .find(|(l, k, _)| *l == link && *k == nth)
                    .ok_or_else(|| format!("no mesh for link '{link}' collision {nth}"))?;
                let indent = &rest[..g0]
                    .rsplit('\n')
                    .next()
                    .map(|l| l.len() - l.trim_start().len())
                    .map(|n| " ".repeat(n + 2))
                    .unwrap_or_default();
                out.push_str(&rest[..g0]);
                write!(out, "<geometry>\n{indent}<mesh filename=\"{file}\"/>\n").ok();
                out.push_str(&indent[2.min(indent.len())..]);
                rest = &rest[g1..];
                nth += 1;
            }
            _ => break,
        }
        if !noted && let Some(p) = out.find("<robot ") {
            out.insert_str(p, &note);
            noted = true;
        }
    }
    out.push_str(rest);
    Ok(out)
}

/// Binary STL: an 80-byte header, the triangle count, then per triangle its
/// unit normal, three vertices (f32) and a zero attribute word.
fn binary_stl(m: &TriangleMesh, title: &str) -> Vec<u8> {
    let mut b = Vec::with_capacity(84 + 50 * m.triangles.len());
    let mut header = [b' '; 80];
    let label = format!("rrt-planner sm465_meshes {title}");
    header[..label.len().min(80)].copy_from_slice(&label.as_bytes()[..label.len().min(80)]);
    b.extend_from_slice(&header);
    b.extend_from_slice(&(m.triangles.len() as u32).to_le_bytes());
    for t in &m.triangles {
        let [p, q, r] = t.map(|i| m.vertices[i as usize]);
        let n = (q - p)
            .cross(&(r - p))
            .try_normalize(0.0)
            .unwrap_or_default();
        for v in [n, p.coords, q.coords, r.coords] {
            for c in v.iter() {
                b.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&0u16.to_le_bytes());
    }
    b
}

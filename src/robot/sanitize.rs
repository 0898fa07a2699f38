//! A pass over the URDF text before urdf-rs reads it. urdf-rs fails the
//! whole file on a visual it cannot represent (an unknown geometry element,
//! a `<texture/>` without filename) with a message that names no element;
//! but visuals only colour pictures, never the plan. So such visuals and
//! textures are cut out with a one-line warning each, and an unknown
//! *collision* geometry becomes an error that names its link.

use std::borrow::Cow;
use std::ops::Range;
use std::path::Path;

use super::guard::{Element, children};
use crate::error::UrdfError;

const GEOMETRIES: [&str; 5] = ["box", "cylinder", "sphere", "mesh", "capsule"];

/// What to cut from a scanned file: a flag per element (set for everything
/// inside a cut element too), and the warnings, one per cut.
pub(super) struct Cuts {
    pub(super) cut: Vec<bool>,
    pub(super) warnings: Vec<String>,
}

/// Decides the cuts on the guard's scan, so the file is not parsed again
/// for them.
pub(super) fn cuts(elements: &[Element], path: &Path) -> Result<Cuts, UrdfError> {
    let none = vec![false; elements.len()];
    let kids = children(elements, &none);
    let mut cut = none;
    let mut warnings = Vec::new();
    let mut warn = |what: String| warnings.push(format!("{}: {what}", path.display()));
    let named = |of: usize, name: &'static str| {
        kids[of]
            .iter()
            .copied()
            .filter(move |&c| local_name(&elements[c]) == name)
    };
    let textures_without_file = |material: usize| {
        named(material, "texture").filter(|&t| elements[t].attr("filename").is_none())
    };
    let shape = |element: usize| {
        let geometry = named(element, "geometry").next()?;
        kids[geometry].first().copied()
    };
    let robot = 0;
    for material in named(robot, "material") {
        for texture in textures_without_file(material) {
            warn(format!(
                "material '{}': <texture> has no filename; ignored",
                elements[material].attr("name").unwrap_or("")
            ));
            cut[texture] = true;
        }
    }
    for link in named(robot, "link") {
        let name = elements[link].attr("name").unwrap_or("");
        for visual in named(link, "visual") {
            if let Some(problem) = visual_problem(shape(visual).map(|s| &elements[s])) {
                warn(format!(
                    "link '{name}': {problem}; the visual is ignored (visuals do not affect planning)"
                ));
                cut[visual] = true;
                continue;
            }
            for material in named(visual, "material") {
                for texture in textures_without_file(material) {
                    warn(format!(
                        "link '{name}': visual material's <texture> has no filename; ignored"
                    ));
                    cut[texture] = true;
                }
            }
        }
        for collision in named(link, "collision") {
            if let Some(kind) = shape(collision)
                .map(|s| local_name(&elements[s]))
                .filter(|k| !GEOMETRIES.contains(k))
            {
                return Err(UrdfError::UnsupportedGeometry {
                    path: path.to_path_buf(),
                    link: name.to_string(),
                    kind: kind.to_string(),
                });
            }
        }
    }
    // Parents come before their children in document order.
    for i in 0..elements.len() {
        if let Some(p) = elements[i].parent
            && cut[p]
        {
            cut[i] = true;
        }
    }
    Ok(Cuts { cut, warnings })
}

/// An element's name without its namespace prefix, as XML readers match
/// names.
fn local_name(e: &Element) -> &str {
    e.name.rsplit(':').next().unwrap_or(&e.name)
}

fn visual_problem(shape: Option<&Element>) -> Option<String> {
    let Some(shape) = shape else {
        return Some("<visual> has no geometry".into());
    };
    let kind = local_name(shape);
    if !GEOMETRIES.contains(&kind) {
        return Some(format!("visual geometry <{kind}> is unsupported"));
    }
    if kind == "mesh" && shape.attr("filename").is_none() {
        return Some("visual <mesh> has no filename".into());
    }
    None
}

/// `text` without the byte ranges `cut` (a range inside another is
/// covered by it).
pub(super) fn without<'t>(text: &'t str, mut cut: Vec<Range<usize>>) -> Cow<'t, str> {
    if cut.is_empty() {
        return Cow::Borrowed(text);
    }
    cut.sort_by_key(|r| r.start);
    let mut out = String::with_capacity(text.len());
    let mut at = 0;
    for r in cut {
        if r.start < at {
            continue;
        }
        out.push_str(&text[at..r.start]);
        at = r.end;
    }
    out.push_str(&text[at..]);
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text without what is cut, and the warnings.
    fn clean<'t>(text: &'t str, path: &Path) -> Result<(Cow<'t, str>, Vec<String>), UrdfError> {
        let scan = super::super::guard::scan_xml(text, path)?;
        let Cuts { cut, warnings } = cuts(&scan.elements, path)?;
        let ranges = (0..cut.len())
            .filter(|&i| cut[i] && scan.elements[i].parent.is_none_or(|p| !cut[p]))
            .map(|i| scan.elements[i].range.clone())
            .collect();
        Ok((without(text, ranges), warnings))
    }

    const URDF: &str = r#"<robot name="r">
  <material name="skin"><texture/></material>
  <link name="a">
    <visual><geometry><cone radius="1" length="2"/></geometry></visual>
    <visual>
      <geometry><box size="1 1 1"/></geometry>
      <material name="m"><texture/></material>
    </visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
</robot>"#;

    #[test]
    fn cuts_bad_visuals_and_textures_with_one_warning_each() {
        let (text, warnings) = clean(URDF, Path::new("r.urdf")).unwrap();
        assert!(!text.contains("cone") && !text.contains("texture"));
        assert!(text.contains(r#"<box size="1 1 1"/>"#));
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert!(warnings.iter().all(|w| w.starts_with("r.urdf: ")));
        assert!(
            warnings
                .iter()
                .any(|w| w.contains("link 'a'") && w.contains("<cone>"))
        );
        assert!(warnings.iter().any(|w| w.contains("material 'skin'")));
    }

    #[test]
    fn unknown_collision_geometry_is_an_error_naming_the_link() {
        let text = URDF.replace(
            r#"<collision><geometry><box size="1 1 1"/>"#,
            r#"<collision><geometry><cone radius="1" length="2"/>"#,
        );
        match clean(&text, Path::new("r.urdf")) {
            Err(UrdfError::UnsupportedGeometry { link, kind, .. }) => {
                assert_eq!((link.as_str(), kind.as_str()), ("a", "cone"));
            }
            other => panic!("expected UnsupportedGeometry, got {other:?}"),
        }
    }

    #[test]
    fn clean_text_is_passed_through_unchanged() {
        let text = r#"<robot name="r"><link name="a"/></robot>"#;
        let (out, warnings) = clean(text, Path::new("r.urdf")).unwrap();
        assert!(matches!(out, Cow::Borrowed(_)));
        assert!(warnings.is_empty());
    }
}

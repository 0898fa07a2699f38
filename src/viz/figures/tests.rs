use super::*;
use crate::geometry::Geometry;
use crate::viz::scene::{Material, SceneShape, Solid};
use crate::viz::test_scene;

fn renderer() -> Renderer {
    Renderer::new(2).expect("renderer")
}

/// Pixels whose colour satisfies `pred`.
fn count(img: &image::RgbImage, pred: impl Fn(i32, i32, i32) -> bool) -> usize {
    img.pixels()
        .filter(|p| pred(i32::from(p[0]), i32::from(p[1]), i32::from(p[2])))
        .count()
}

fn grey(r: i32, g: i32, b: i32) -> bool {
    let (hi, lo) = (r.max(g).max(b), r.min(g).min(b));
    hi - lo <= 8 && lo >= 70 && hi <= 215
}

fn shaft(r: i32, g: i32, b: i32) -> bool {
    r >= g && g > b + 5 && r - b > 40
}

fn path_red(r: i32, g: i32, b: i32) -> bool {
    r > 170 && g < 80 && b < 110 && r - b > 100
}

#[test]
fn figures_are_written_and_show_the_scene() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("figs");
    let info = FigureInfo {
        title: "rrt-connect, seed 7, 23 ms, path 0.61 m".to_string(),
    };
    let t0 = std::time::Instant::now();
    let files = renderer()
        .write_figures(
            &out,
            &test_scene::scene(),
            &test_scene::path(),
            &test_scene::search(),
            &info,
        )
        .expect("figures");
    eprintln!("figures: {:?}", t0.elapsed());
    assert_eq!(files.len(), 8);
    for name in ["tree_iso", "tree_yz", "path_iso", "path_yz"] {
        if let Ok(keep) = std::env::var("VIZ_KEEP") {
            let _ = std::fs::create_dir_all(&keep);
            for ext in ["png", "svg"] {
                let _ = std::fs::copy(
                    out.join(format!("{name}.{ext}")),
                    Path::new(&keep).join(format!("{name}.{ext}")),
                );
            }
        }
        for ext in ["png", "svg"] {
            let f = out.join(format!("{name}.{ext}"));
            assert!(files.contains(&f), "{f:?} not reported");
            let len = std::fs::metadata(&f).expect("written").len();
            assert!(len > 10_000, "{f:?} only {len} bytes");
        }
        let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).expect("svg");
        assert!(svg.contains("<svg") && svg.contains("rrt-connect, seed 7"));
        let img = image::open(out.join(format!("{name}.png")))
            .expect("png decodes")
            .to_rgb8();
        assert_eq!(img.dimensions(), (FIGURE_WIDTH, FIGURE_HEIGHT));
        let (g, s) = (count(&img, grey), count(&img, shaft));
        assert!(g > 20_000, "{name}: {g} case-grey pixels");
        assert!(s > 1_000, "{name}: {s} shaft pixels");
        if name.starts_with("path") {
            let p = count(&img, path_red);
            assert!(p > 300, "{name}: {p} path pixels");
        } else {
            let green = count(&img, |r, g, b| g > 130 && r < 60 && b < 60);
            assert!(green > 100, "{name}: {green} sample pixels");
        }
    }
}

#[test]
fn mesh_geometry_without_triangles_is_reported_by_link() {
    let mut scene = test_scene::scene();
    scene.world.push(SceneShape {
        link: "case_cover".to_string(),
        solid: Solid::Primitive(Geometry::Mesh {
            filename: "package://gearbox/cover.stl".to_string(),
            scale: nalgebra::Vector3::repeat(1.0),
        }),
        pose: nalgebra::Isometry3::identity(),
        material: Material::rgba([0.5, 0.5, 0.5, 1.0]),
    });
    let dir = tempfile::tempdir().expect("tempdir");
    let err = renderer()
        .write_figures(
            dir.path(),
            &scene,
            &test_scene::path(),
            &SearchView::default(),
            &FigureInfo::default(),
        )
        .expect_err("mesh must be refused");
    match err {
        VizError::MeshUnsupported { link, filename } => {
            assert_eq!(link, "case_cover");
            assert!(filename.ends_with("cover.stl"));
        }
        other => panic!("unexpected {other}"),
    }
}

#[test]
fn empty_path_still_draws_the_trees() {
    let dir = tempfile::tempdir().expect("tempdir");
    let files = renderer()
        .write_figures(
            dir.path(),
            &test_scene::scene(),
            &PathView { poses: Vec::new() },
            &test_scene::search(),
            &FigureInfo {
                title: "rrt, no path".to_string(),
            },
        )
        .expect("figures");
    assert_eq!(files.len(), 8);
}

/// A world made of one triangle mesh (a square pyramid in a vivid green)
/// is drawn in its material's colour, and names it in the legend.
#[test]
fn mesh_solids_are_drawn_in_their_colour() {
    use nalgebra::Point3;
    use std::sync::Arc;
    let pyramid = crate::mesh::TriangleMesh {
        vertices: vec![
            Point3::new(-0.1, -0.1, 0.0),
            Point3::new(0.1, -0.1, 0.0),
            Point3::new(0.1, 0.1, 0.0),
            Point3::new(-0.1, 0.1, 0.0),
            Point3::new(0.0, 0.0, 0.15),
        ],
        triangles: vec![
            [0, 2, 1],
            [0, 3, 2],
            [0, 1, 4],
            [1, 2, 4],
            [2, 3, 4],
            [3, 0, 4],
        ],
    };
    let mut scene = test_scene::scene();
    scene.world = vec![SceneShape {
        link: "pyramid".to_string(),
        solid: Solid::Mesh(Arc::new(pyramid)),
        pose: nalgebra::Isometry3::identity(),
        material: Material {
            name: Some("verdigris".to_string()),
            rgba: [0.1, 0.8, 0.3, 1.0],
        },
    }];
    let dir = tempfile::tempdir().expect("tempdir");
    renderer()
        .write_figures(
            dir.path(),
            &scene,
            &test_scene::path(),
            &SearchView::default(),
            &FigureInfo::default(),
        )
        .expect("figures");
    let img = image::open(dir.path().join("path_iso.png"))
        .expect("png")
        .to_rgb8();
    // Green-dominant pixels: the pyramid (half opaque over white).
    let green = count(&img, |r, g, b| g > r + 40 && g > b + 30);
    assert!(green > 2_000, "{green} pyramid pixels");
    let svg = std::fs::read_to_string(dir.path().join("path_iso.svg")).expect("svg");
    assert!(svg.contains("verdigris"), "legend names the material");
}

//! Pictures of a planning run: static figures (PNG + SVG), an animated GIF of
//! the part moving along its path, and a binary glTF scene with the motion as
//! an animation.
//!
//! Everything here draws from the plain data in [`scene`], which
//! [`visuals::scene_from_models`] builds from the URDF's visual elements and
//! material colours. The figures and frames come from a small
//! painter's-algorithm projector of our own (flat-shaded, translucent faces
//! sorted back to front) that hands 2-D polygons to `plotters`; a
//! [`Renderer`] owns the font and the threads it draws with, so nothing here
//! is process-wide. The same inputs give byte-identical files.
//!
//! Figures: [`camera`] (views), `tessellate` and `bounds` (solids to faces),
//! `solids` (faces in their colours), `raster` (painting faces), `axes`,
//! `legend`, `overlay` (lines, markers, progress), `text` (the owned font),
//! `render` (one picture), [`figures`] and [`animate`] (the files). glTF:
//! [`gltf`].

pub mod animate;
mod axes;
mod bounds;
pub mod camera;
pub mod figures;
pub mod gltf;
mod legend;
mod motion;
mod overlay;
mod raster;
mod render;
pub mod scene;
mod solids;
mod tessellate;
mod text;
pub mod visuals;

#[cfg(test)]
pub(crate) mod test_scene;
#[cfg(test)]
mod tests;

use std::path::PathBuf;

pub use self::camera::{ParseViewError, View};
pub use self::gltf::write_glb;
pub use self::render::Renderer;
pub use self::visuals::{MeshSource, Posed, no_meshes, scene_from_models};

/// Everything that can go wrong while writing a picture. Each variant names
/// the file (or the link, or the model) it is about.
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
    #[error("link {link:?}: mesh geometry {filename:?} has no loaded triangles to draw")]
    MeshUnsupported { link: String, filename: String },
    #[error("link {link:?}: a mesh triangle names a vertex the mesh does not have")]
    BadMesh { link: String },
    #[error("model {model:?}: {source}")]
    Model {
        model: String,
        #[source]
        source: crate::error::ModelError,
    },
    #[error("font: {message}")]
    Font { message: String },
    #[error("drawing threads: {message}")]
    Threads { message: String },
}

/// Text shown on every picture.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FigureInfo {
    /// Title line, e.g. "rrt-connect, seed 7, path 0.61 m".
    pub title: String,
}

#![warn(missing_docs)]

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
    /// A file or directory could not be written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// plotters could not draw a figure or frame.
    #[error("{}: drawing failed: {message}", path.display())]
    Draw {
        /// The picture being drawn.
        path: PathBuf,
        /// plotters' description.
        message: String,
    },
    /// The GIF encoder failed.
    #[error("{}: GIF encoding failed: {source}", path.display())]
    Gif {
        /// The animation file.
        path: PathBuf,
        /// The encoder's error.
        #[source]
        source: gif::EncodingError,
    },
    /// The glTF document could not be built or serialised.
    #[error("{}: glTF export failed: {message}", path.display())]
    Gltf {
        /// The .glb file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// An animation or glTF scene was asked for a path without poses.
    #[error("{}: the path has no poses", path.display())]
    EmptyPath {
        /// The file that was to be written.
        path: PathBuf,
    },
    /// A shape is a mesh reference whose triangles were not supplied (see
    /// [`visuals::MeshSource`]).
    #[error("link {link:?}: mesh geometry {filename:?} has no loaded triangles to draw")]
    MeshUnsupported {
        /// The link the shape belongs to.
        link: String,
        /// The mesh file the URDF names.
        filename: String,
    },
    /// A triangle mesh with an out-of-range vertex index.
    #[error("link {link:?}: a mesh triangle names a vertex the mesh does not have")]
    BadMesh {
        /// The link the mesh belongs to.
        link: String,
    },
    /// A model could not be posed (a configuration of the wrong length).
    #[error("model {model:?}: {source}")]
    Model {
        /// The URDF robot name.
        model: String,
        /// The kinematics error.
        #[source]
        source: Box<crate::error::ModelError>,
    },
    /// The font given to a [`Renderer`] is not a usable font.
    #[error("font: {message}")]
    Font {
        /// What is wrong with it.
        message: String,
    },
    /// A [`Renderer`]'s worker threads could not be started.
    #[error("drawing threads: {message}")]
    Threads {
        /// rayon's description.
        message: String,
    },
}

/// Text shown on every picture.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FigureInfo {
    /// Title line, e.g. "rrt-connect, seed 7, path 0.61 m".
    pub title: String,
}

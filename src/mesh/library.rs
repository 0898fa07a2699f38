//! Mesh files found, read and shared: a robot's links often use one file
//! many times (left and right, visual and collision), and a benchmark loads
//! the same model again and again.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use nalgebra::Vector3;

use super::{MeshResolver, TriangleMesh, load_mesh};
use crate::error::ModelError;

/// Scale factors by their bits: two scales share a cache entry only when
/// they are the same numbers.
type Key = (PathBuf, [u64; 3]);

/// A [`MeshResolver`] and a cache of loaded meshes by (file, scale).
/// `Send + Sync`: one library can serve threads building models at once.
#[derive(Debug, Default)]
pub struct MeshLibrary {
    resolver: MeshResolver,
    cache: Mutex<HashMap<Key, Arc<TriangleMesh>>>,
}

impl MeshLibrary {
    /// A library that finds files with `resolver`, with an empty cache.
    pub fn new(resolver: MeshResolver) -> Self {
        MeshLibrary {
            resolver,
            cache: Mutex::new(HashMap::new()),
        }
    }

    /// How mesh URIs are turned into files.
    pub fn resolver(&self) -> &MeshResolver {
        &self.resolver
    }

    /// The mesh a URDF `<mesh filename scale>` of `link` names, for the
    /// URDF file `tree_source`. Errors name the URDF, the link and the URI.
    pub fn mesh_for(
        &self,
        tree_source: &Path,
        link: &str,
        filename: &str,
        scale: &Vector3<f64>,
    ) -> Result<Arc<TriangleMesh>, ModelError> {
        let file = self
            .resolver
            .resolve(tree_source, filename)
            .map_err(|source| ModelError::MeshNotFound {
                path: tree_source.to_path_buf(),
                link: link.to_string(),
                uri: filename.to_string(),
                source: Box::new(source),
            })?;
        // Two URIs for one file (relative and package://) share an entry.
        let canonical = std::fs::canonicalize(&file).unwrap_or_else(|_| file.clone());
        let key = (canonical, [scale.x, scale.y, scale.z].map(f64::to_bits));
        if let Some(mesh) = self.lock().get(&key) {
            return Ok(Arc::clone(mesh));
        }
        // Loaded without the lock held, so threads read different files at
        // once; a file two threads race for is read twice, kept once.
        let mesh = load_mesh(&file, scale).map_err(|source| ModelError::MeshFile {
            path: tree_source.to_path_buf(),
            link: link.to_string(),
            uri: filename.to_string(),
            source: Box::new(source),
        })?;
        let mut cache = self.lock();
        Ok(Arc::clone(
            cache.entry(key).or_insert_with(|| Arc::new(mesh)),
        ))
    }

    /// How many distinct (file, scale) meshes are loaded.
    pub fn cached(&self) -> usize {
        self.lock().len()
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<Key, Arc<TriangleMesh>>> {
        // A panic while holding the lock cannot leave the map half-written
        // (insertions are single calls), so a poisoned lock is still good.
        self.cache.lock().unwrap_or_else(|e| e.into_inner())
    }
}

//! Where a URDF `<mesh filename>` is on disk, found the way ROS finds it.
//!
//! - a relative path: against the URDF file's directory;
//! - `file:///abs/path`, or a plain absolute path: as written;
//! - `package://NAME/rest`: first the user's package directories (each
//!   `DIR/NAME/rest`, or `DIR/rest` when `DIR/package.xml` is named NAME),
//!   then `ROS_PACKAGE_PATH` (each `DIR/NAME`, then a package.xml naming
//!   NAME up to [`CRAWL_DEPTH`] levels below DIR, as rospack crawls), then
//!   `AMENT_PREFIX_PATH` (`PREFIX/share/NAME`, as ament_index does).
//!
//! `package:///NAME/rest` (three slashes) is read as `package://NAME/rest`:
//! pinocchio accepts it, and robot collections made for pinocchio use it.

use std::path::{Path, PathBuf};

use crate::error::ResolveError;

/// How far below a `ROS_PACKAGE_PATH` entry a package.xml is looked for.
/// rospack crawls without limit; a bound keeps a stray `/` entry cheap.
pub const CRAWL_DEPTH: usize = 3;

/// Turns mesh URIs into files. Construct with [`MeshResolver::new`] (no
/// environment) or [`MeshResolver::from_env`].
#[derive(Debug, Clone, Default)]
pub struct MeshResolver {
    package_paths: Vec<PathBuf>,
    ros_package_path: Vec<PathBuf>,
    ament_prefix_path: Vec<PathBuf>,
}

impl MeshResolver {
    /// Only the given package directories (`--package-path`), no
    /// environment variables.
    pub fn new(package_paths: Vec<PathBuf>) -> Self {
        MeshResolver {
            package_paths,
            ..Self::default()
        }
    }

    /// `extra_dirs` first, then `ROS_PACKAGE_PATH` and `AMENT_PREFIX_PATH`
    /// as they are set now.
    pub fn from_env(extra_dirs: Vec<PathBuf>) -> Self {
        let var = |name: &str| search_path(std::env::var_os(name).as_deref());
        Self::new(extra_dirs)
            .with_ros_package_path(var("ROS_PACKAGE_PATH"))
            .with_ament_prefix_path(var("AMENT_PREFIX_PATH"))
    }

    /// Directories searched as `ROS_PACKAGE_PATH` entries.
    pub fn with_ros_package_path(mut self, dirs: Vec<PathBuf>) -> Self {
        self.ros_package_path = dirs;
        self
    }

    /// Prefixes searched as `AMENT_PREFIX_PATH` entries.
    pub fn with_ament_prefix_path(mut self, prefixes: Vec<PathBuf>) -> Self {
        self.ament_prefix_path = prefixes;
        self
    }

    /// The user's package directories, searched first for `package://` URIs.
    pub fn package_paths(&self) -> &[PathBuf] {
        &self.package_paths
    }

    /// The file `uri` (a URDF `filename`) names, for a URDF at `urdf_file`.
    pub fn resolve(&self, urdf_file: &Path, uri: &str) -> Result<PathBuf, ResolveError> {
        if let Some(rest) = uri.strip_prefix("package://") {
            return self.resolve_package(rest);
        }
        if let Some(rest) = uri.strip_prefix("file://") {
            if !rest.starts_with('/') {
                return Err(ResolveError::BadUri {
                    reason: "a file:// URI must be file:///absolute/path".into(),
                });
            }
            return first_file(vec![PathBuf::from(rest)], Vec::new(), None);
        }
        if let Some((scheme, _)) = uri.split_once("://") {
            return Err(ResolveError::BadUri {
                reason: format!(
                    "scheme '{scheme}' is not supported (use package://, file:// or a path)"
                ),
            });
        }
        if uri.is_empty() {
            return Err(ResolveError::BadUri {
                reason: "the filename is empty".into(),
            });
        }
        let path = Path::new(uri);
        let full = if path.is_absolute() {
            path.to_path_buf()
        } else {
            let dir = urdf_file.parent().filter(|d| !d.as_os_str().is_empty());
            dir.unwrap_or(Path::new(".")).join(path)
        };
        first_file(vec![full], Vec::new(), None)
    }

    fn resolve_package(&self, rest: &str) -> Result<PathBuf, ResolveError> {
        let rest = rest.trim_start_matches('/');
        let Some((name, inside)) = rest
            .split_once('/')
            .filter(|(n, i)| !n.is_empty() && !i.is_empty())
        else {
            return Err(ResolveError::BadUri {
                reason: "expected package://PACKAGE/path/to/file".into(),
            });
        };
        let mut candidates = Vec::new();
        let mut crawled = Vec::new();
        for dir in &self.package_paths {
            candidates.push(dir.join(name).join(inside));
            if package_name(dir).as_deref() == Some(name) {
                candidates.push(dir.join(inside));
            }
        }
        for dir in &self.ros_package_path {
            candidates.push(dir.join(name).join(inside));
            let found = crawl(dir, name, CRAWL_DEPTH);
            if found.is_empty() {
                crawled.push(format!(
                    "{} (no package.xml named '{name}' within {CRAWL_DEPTH} levels)",
                    dir.display()
                ));
            }
            for package in found {
                let file = package.join(inside);
                if !candidates.contains(&file) {
                    candidates.push(file);
                }
            }
        }
        for prefix in &self.ament_prefix_path {
            candidates.push(prefix.join("share").join(name).join(inside));
        }
        first_file(candidates, crawled, Some(name))
    }
}

/// The first candidate that is a file; else every candidate, then the
/// searches that found no package, as the error.
/// A colon-separated search path; empty entries (`a::b`, a trailing
/// colon) name no directory.
fn search_path(value: Option<&std::ffi::OsStr>) -> Vec<PathBuf> {
    value
        .map(|v| {
            std::env::split_paths(v)
                .filter(|p| !p.as_os_str().is_empty())
                .collect()
        })
        .unwrap_or_default()
}

fn first_file(
    candidates: Vec<PathBuf>,
    searches: Vec<String>,
    package: Option<&str>,
) -> Result<PathBuf, ResolveError> {
    if let Some(found) = candidates.iter().find(|c| c.is_file()) {
        return Ok(found.clone());
    }
    let mut looked_in: Vec<String> = candidates.iter().map(|c| c.display().to_string()).collect();
    looked_in.extend(searches);
    Err(ResolveError::NotFound {
        package: package.map(str::to_string),
        looked_in,
    })
}

/// The `<name>` of `dir/package.xml`, if it has one.
fn package_name(dir: &Path) -> Option<String> {
    let text = std::fs::read_to_string(dir.join("package.xml")).ok()?;
    let doc = roxmltree::Document::parse(&text).ok()?;
    let name = doc
        .root_element()
        .children()
        .find(|n| n.has_tag_name("name"))?
        .text()?
        .trim()
        .to_string();
    Some(name)
}

/// Package directories named `name` at most `depth` levels below `dir`
/// (`dir` itself included). As in rospack, a package's own subdirectories
/// are not searched for further packages.
fn crawl(dir: &Path, name: &str, depth: usize) -> Vec<PathBuf> {
    if dir.join("package.xml").is_file() {
        return match package_name(dir) {
            Some(n) if n == name => vec![dir.to_path_buf()],
            _ => Vec::new(),
        };
    }
    if depth == 0 {
        return Vec::new();
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut subdirs: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        })
        .collect();
    // Directory order is the file system's; sorting keeps the result
    // the same on every machine.
    subdirs.sort();
    subdirs
        .iter()
        .flat_map(|d| crawl(d, name, depth - 1))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn search_paths_drop_empty_entries() {
        let dirs = search_path(Some(std::ffi::OsStr::new("/a::/b/c:")));
        assert_eq!(dirs, vec![PathBuf::from("/a"), PathBuf::from("/b/c")]);
        assert!(search_path(None).is_empty());
    }

    #[test]
    fn crawl_is_bounded_and_stops_at_packages() {
        let dir = tempfile::tempdir().unwrap();
        let put = |rel: &str, name: &str| {
            let d = dir.path().join(rel);
            std::fs::create_dir_all(&d).unwrap();
            let xml = format!("<package><name>{name}</name></package>");
            std::fs::write(d.join("package.xml"), xml).unwrap();
        };
        put("a/p", "p");
        // Inside package p: not a separate package for rospack.
        put("a/p/inner", "q");
        put("b/c/d/e/deep", "p");
        let found = crawl(dir.path(), "p", CRAWL_DEPTH);
        assert_eq!(found, vec![dir.path().join("a/p")]);
        assert!(crawl(dir.path(), "q", CRAWL_DEPTH).is_empty());
        assert_eq!(crawl(dir.path(), "p", 6).len(), 2);
    }
}

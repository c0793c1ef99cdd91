//! Writing a command's files all or nothing. Every command that writes files (`run`, `raster`,
//! `render`, `diff`, `check --mine`'s picture) first builds everything in memory; then an
//! [`OutputSet`] writes each file to a temporary name beside its destination, and only when all
//! are written renames them into place, moving aside the files they replace. A failure at any
//! step — an input that cannot be read, a full disk, a folder that cannot be written — puts the
//! replaced files back and removes everything new, including folders it created: the output
//! folder is left as it was.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::error::{Result, TutorError};

/// Files to write together, and files to remove with them.
#[derive(Debug, Default)]
pub struct OutputSet {
    files: Vec<(PathBuf, Vec<u8>)>,
    removals: Vec<PathBuf>,
}

/// `dir/.name.SUFFIX-PID`: a hidden sibling of `path`, on the same file system.
fn sibling(path: &Path, suffix: &str) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.{suffix}-{}", std::process::id()))
}

impl OutputSet {
    /// An empty set.
    pub fn new() -> OutputSet {
        OutputSet::default()
    }

    /// Adds a file to write (a later file of the same path replaces an earlier one).
    pub fn add(&mut self, path: impl Into<PathBuf>, bytes: Vec<u8>) {
        let path = path.into();
        self.files.retain(|(p, _)| *p != path);
        self.files.push((path, bytes));
    }

    /// Adds a file to remove if it exists (an output of an earlier run that this one does not make).
    pub fn remove(&mut self, path: impl Into<PathBuf>) {
        self.removals.push(path.into());
    }

    /// The paths to write, in order.
    pub fn paths(&self) -> Vec<PathBuf> {
        self.files.iter().map(|(p, _)| p.clone()).collect()
    }

    /// Writes every file, or none; returns the paths written.
    pub fn commit(self) -> Result<Vec<PathBuf>> {
        let werr = |path: &Path| {
            let path = path.to_path_buf();
            move |cause| TutorError::Write { path, cause }
        };
        let mut created = Vec::new();
        let result = self.stage(&mut created).and_then(|staged| self.swap(&staged));
        match result {
            Ok(()) => Ok(self.paths()),
            Err((path, cause)) => {
                // Folders made here, deepest first; only if they are empty again.
                for dir in created.iter().rev() {
                    let _ = std::fs::remove_dir(dir);
                }
                Err(werr(&path)(cause))
            }
        }
    }

    /// Creates the folders and writes every file to its temporary name.
    fn stage(
        &self,
        created: &mut Vec<PathBuf>,
    ) -> std::result::Result<Vec<PathBuf>, (PathBuf, std::io::Error)> {
        let dirs: BTreeSet<PathBuf> =
            self.files.iter().filter_map(|(p, _)| p.parent().map(Path::to_path_buf)).collect();
        for dir in dirs.iter().filter(|d| !d.as_os_str().is_empty()) {
            let mut missing: Vec<PathBuf> =
                dir.ancestors().take_while(|a| !a.exists()).map(Path::to_path_buf).collect();
            missing.retain(|a| !a.as_os_str().is_empty());
            std::fs::create_dir_all(dir).map_err(|e| (dir.clone(), e))?;
            created.extend(missing.into_iter().rev());
        }
        let mut staged = Vec::new();
        for (path, bytes) in &self.files {
            if path.is_dir() {
                let e = std::io::Error::new(
                    std::io::ErrorKind::IsADirectory,
                    crate::t!("error-output-is-folder"),
                );
                return Err(self.unstage(&staged, path, e));
            }
            let tmp = sibling(path, "tmp-tutor");
            if let Err(e) = std::fs::write(&tmp, bytes) {
                let _ = std::fs::remove_file(&tmp);
                return Err(self.unstage(&staged, path, e));
            }
            staged.push(tmp);
        }
        Ok(staged)
    }

    fn unstage(&self, staged: &[PathBuf], path: &Path, e: std::io::Error) -> (PathBuf, std::io::Error) {
        for tmp in staged {
            let _ = std::fs::remove_file(tmp);
        }
        (path.to_path_buf(), e)
    }

    /// Moves the replaced files aside and the staged ones into place; on a failure, undoes it.
    fn swap(&self, staged: &[PathBuf]) -> std::result::Result<(), (PathBuf, std::io::Error)> {
        // (destination, its old file moved aside if it had one)
        let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        let undo = |done: &[(PathBuf, Option<PathBuf>)]| {
            for (dest, old) in done.iter().rev() {
                match old {
                    Some(old) => {
                        let _ = std::fs::rename(old, dest);
                    }
                    None => {
                        let _ = std::fs::remove_file(dest);
                    }
                }
            }
            for tmp in staged {
                let _ = std::fs::remove_file(tmp);
            }
        };
        let targets =
            self.files.iter().map(|(p, _)| (p, true)).chain(self.removals.iter().map(|p| (p, false)));
        for (k, (dest, is_new)) in targets.enumerate() {
            let old = if dest.is_file() {
                let aside = sibling(dest, "old-tutor");
                if let Err(e) = std::fs::rename(dest, &aside) {
                    undo(&done);
                    return Err((dest.clone(), e));
                }
                Some(aside)
            } else {
                None
            };
            if is_new {
                if let Err(e) = std::fs::rename(&staged[k], dest) {
                    done.push((dest.clone(), old));
                    undo(&done);
                    return Err((dest.clone(), e));
                }
            }
            done.push((dest.clone(), old));
        }
        for (_, old) in done {
            if let Some(old) = old {
                let _ = std::fs::remove_file(old);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("tutor-output-set-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn a_set_writes_every_file_and_removes_the_stale_ones() {
        let dir = scratch("ok");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("a.txt"), b"old a").unwrap();
        std::fs::write(dir.join("stale.txt"), b"stale").unwrap();
        let mut set = OutputSet::new();
        set.add(dir.join("a.txt"), b"new a".to_vec());
        set.add(dir.join("sub/b.txt"), b"b".to_vec());
        set.remove(dir.join("stale.txt"));
        set.commit().unwrap();
        assert_eq!(std::fs::read(dir.join("a.txt")).unwrap(), b"new a");
        assert_eq!(std::fs::read(dir.join("sub/b.txt")).unwrap(), b"b");
        assert!(!dir.join("stale.txt").exists());
        let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names.len(), 2, "no temporary file is left: {names:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_set_that_fails_leaves_the_folder_as_it_was() {
        let dir = scratch("fail");
        std::fs::create_dir_all(dir.join("c.txt")).unwrap();
        std::fs::write(dir.join("a.txt"), b"old a").unwrap();
        let mut set = OutputSet::new();
        set.add(dir.join("a.txt"), b"new a".to_vec());
        set.add(dir.join("new/b.txt"), b"b".to_vec());
        // A folder where a file should go: the third write fails.
        set.add(dir.join("c.txt"), b"c".to_vec());
        let err = set.commit().unwrap_err().to_string();
        assert!(err.contains("c.txt"), "{err}");
        assert_eq!(std::fs::read(dir.join("a.txt")).unwrap(), b"old a");
        assert!(!dir.join("new").exists(), "a folder made for the set is removed again");
        let mut names: Vec<_> =
            std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        names.sort();
        assert_eq!(names, ["a.txt", "c.txt"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

//! Writing output files so that a failure never costs the old output.
//!
//! In: a target path and what to write (bytes, text, or a closure writing to a stream).
//! Out: the file at the path, complete, or an [`Error::Io`] naming the path, with the old file
//! (if any) untouched.
//!
//! Every file the crate writes (PNG renders and plots, OBJ meshes, trade-off results, the
//! handbook's pages) goes through [`write_with`]: the content is written to a uniquely named
//! temporary file in the target's folder (`.NAME.XXXXXX.tmp`), flushed and synced, given the
//! old file's permissions (or the usual `0666` less the umask), then renamed over the target,
//! which on one file system replaces it atomically. On any failure (a full disk, a file size
//! limit, an encoder error) the temporary file is removed and the target is as it was. A process
//! killed mid-write leaves at most a stray temporary file, never a truncated target.
//!
//! Also here: [`check_extension`] (an output's name must say what is written in it) and
//! [`refuse_overwriting`] (an output must not replace one of the command's inputs).

use crate::error::{Error, Result};
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` atomically (see the module documentation).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    write_with(path, |w| w.write_all(bytes))
}

/// Writes what `write` produces to `path` atomically; the folder is created when missing.
pub fn write_with(path: &Path, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<()> {
    let io = |e: std::io::Error| Error::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let folder = match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    };
    std::fs::create_dir_all(folder).map_err(|e| Error::Io {
        path: folder.display().to_string(),
        message: format!("cannot create the folder: {e}"),
    })?;
    let name = path
        .file_name()
        .map_or("output".into(), |n| n.to_string_lossy().into_owned());
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // as File::create: 0666, less the umask (applied by the system)
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let temporary = builder.tempfile_in(folder).map_err(io)?;
    {
        let mut buffered = std::io::BufWriter::new(temporary.as_file());
        write(&mut buffered).map_err(io)?;
        buffered.flush().map_err(io)?;
    }
    temporary.as_file().sync_all().map_err(io)?;
    if let Ok(old) = std::fs::metadata(path) {
        temporary
            .as_file()
            .set_permissions(old.permissions())
            .map_err(io)?;
    }
    // the temporary file is removed if the rename fails
    temporary.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

/// An error unless `path` ends in `.EXTENSION` (any case): an output's name must say what it
/// holds, so `-o out.jpg` is refused rather than filled with PNG bytes.
pub fn check_extension(path: &Path, extension: &str, flag: &str) -> Result<()> {
    let matches = path
        .extension()
        .is_some_and(|e| e.to_string_lossy().eq_ignore_ascii_case(extension));
    if matches {
        return Ok(());
    }
    let format = extension.to_uppercase();
    Err(Error::input(
        flag,
        format!(
            "`{}`: only {format} is written, give a file name ending in .{extension}",
            crate::error::excerpt(&path.display().to_string())
        ),
    ))
}

/// An error when `output` is one of `inputs` (the same file, by any path), so a command never
/// replaces what it read (`analyze X.obj --fix ghost -o X.obj`).
pub fn refuse_overwriting(output: &Path, inputs: &[&Path], flag: &str) -> Result<()> {
    let Ok(target) = std::fs::canonicalize(output) else {
        return Ok(()); // no file there yet
    };
    for input in inputs {
        if std::fs::canonicalize(input).is_ok_and(|i| i == target) {
            return Err(Error::input(
                flag,
                format!(
                    "`{}` is an input of this command: write the result to another file",
                    crate::error::excerpt(&output.display().to_string())
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder() -> tempfile::TempDir {
        tempfile::tempdir().unwrap()
    }

    fn entries(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn a_write_replaces_the_old_file_whole_and_leaves_no_temporary_file() {
        let dir = folder();
        let path = dir.path().join("out.txt");
        write_file(&path, b"old").unwrap();
        write_file(&path, b"new content").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new content");
        assert_eq!(entries(dir.path()), ["out.txt"]);
    }

    #[test]
    fn a_write_failing_halfway_leaves_the_old_file_untouched_and_no_temporary_file() {
        let dir = folder();
        let path = dir.path().join("render.png");
        write_file(&path, b"the old render").unwrap();
        let failing = |w: &mut dyn Write| {
            w.write_all(&[7u8; 100_000])?;
            Err(std::io::Error::other("no space left on device"))
        };
        let err = write_with(&path, failing).unwrap_err().to_string();
        assert!(err.contains("render.png") && err.contains("no space"), "{err}");
        assert_eq!(std::fs::read(&path).unwrap(), b"the old render");
        assert_eq!(entries(dir.path()), ["render.png"]);
    }

    #[test]
    fn a_folder_that_is_a_file_is_an_error_naming_it() {
        let dir = folder();
        let file = dir.path().join("file");
        write_file(&file, b"x").unwrap();
        let err = write_file(&file.join("out.png"), b"y").unwrap_err().to_string();
        assert!(err.contains("file") && !err.contains('\n'), "{err}");
        assert_eq!(std::fs::read(&file).unwrap(), b"x");
    }

    #[cfg(unix)]
    #[test]
    fn a_replaced_file_keeps_its_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = folder();
        let path = dir.path().join("page.md");
        write_file(&path, b"a").unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o640)).unwrap();
        write_file(&path, b"b").unwrap();
        assert_eq!(
            std::fs::metadata(&path).unwrap().permissions().mode() & 0o777,
            0o640
        );
    }

    #[test]
    fn outputs_must_carry_their_format_s_extension() {
        assert!(check_extension(Path::new("out/render.png"), "png", "--output").is_ok());
        assert!(check_extension(Path::new("R.PNG"), "png", "--output").is_ok());
        for bad in ["out.jpg", "out", "out.png.txt"] {
            let err = check_extension(Path::new(bad), "png", "--output")
                .unwrap_err()
                .to_string();
            assert!(err.starts_with("--output: `") && err.contains(".png"), "{err}");
        }
    }

    #[test]
    fn an_output_that_is_an_input_is_refused_by_any_path() {
        let dir = folder();
        let mesh = dir.path().join("mesh.obj");
        write_file(&mesh, b"v 0 0 0").unwrap();
        let other_spelling = dir.path().join(".").join("mesh.obj");
        assert!(refuse_overwriting(&other_spelling, &[&mesh], "--output").is_err());
        assert!(refuse_overwriting(&dir.path().join("fixed.obj"), &[&mesh], "--output").is_ok());
    }
}

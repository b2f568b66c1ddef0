//! The project's one OpenFOAM plugin: `libhugmbThrust.so`, a six-DoF
//! restraint that pushes the hull along a body-fixed axis (a propeller on
//! the shaft line) with a thrust that holds the surge speed. OpenFOAM
//! v1912's own restraints act in the global frame (springs to fixed
//! anchors, `externalForce` of time) or along the velocity (`linearDamper`),
//! none along the hull; a free-running turn needs one that turns with the
//! hull (a run with the velocity-aligned damper as its "propeller" skidded
//! at 55 deg of drift, pushed along its track while pointing elsewhere).
//!
//! The source is in `openfoam/hugmbThrust/` (with Make/files and
//! Make/options for a full OpenFOAM install: `wmake libso`). Debian's
//! `openfoam` package ships the libraries without headers and without
//! wmake, so [`build`] compiles it with g++ against the headers of the
//! same version's source: `$FOAM_SRC` when it holds them (a full install),
//! else a tree given by the user, else Debian's own source tarball of the
//! installed package (`openfoam_1912.200626.orig.tar.bz2`, 45 MB, checked
//! against the SHA-256 of its Debian source description), unpacked into
//! the cache beside the library. The compiler flags are v1912's wmake rules
//! for linux64Gcc (`-std=c++11 -m64 -DWM_DP -DWM_LABEL_SIZE=32 -O2
//! -DNoRepository -fPIC`), the ones Debian built the libraries with.
//!
//! Where it lives: `$HUGMB_OPENFOAM_PLUGIN` when set, else
//! `$XDG_CACHE_HOME/hugmb/openfoam-v1912/libhugmbThrust-<stamp>.so` (or
//! under `~/.cache`; the stamp is a hash of the source and the flags, so a
//! changed source is built anew). A case gets its own copy
//! (`plugin/libhugmbThrust.so`), so a case folder moved to a cluster carries
//! what it needs.

use crate::error::CfdError;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The restraint's header.
pub const HEADER: &str = include_str!("../openfoam/hugmbThrust/hugmbThrust.H");
/// The restraint's source.
pub const SOURCE: &str = include_str!("../openfoam/hugmbThrust/hugmbThrust.C");
/// The library's file name.
pub const LIBRARY: &str = "libhugmbThrust.so";

/// Debian's source tarball of the installed OpenFOAM (bookworm's
/// `openfoam 1912.200626-1`), and its SHA-256 from the package's `.dsc`.
pub const DEBIAN_SOURCE_URL: &str =
    "https://deb.debian.org/debian/pool/main/o/openfoam/openfoam_1912.200626.orig.tar.bz2";
/// SHA-256 of [`DEBIAN_SOURCE_URL`].
pub const DEBIAN_SOURCE_SHA256: &str =
    "c75ca0f04cc4f49708296c1926cbde9d0138b3fef298fed54270dfe29e2df404";
const DEBIAN_TREE: &str = "openfoam-OpenFOAM-v1912.200626";

/// The source folders whose headers the restraint includes (through
/// sixDoFRigidBodyMotion.H), each flattened into an `lnInclude` as wmake does.
const INCLUDE_DIRS: [&str; 6] = [
    "sixDoFRigidBodyMotion",
    "finiteVolume",
    "meshTools",
    "dynamicMesh",
    "OpenFOAM",
    "OSspecific/POSIX",
];

fn cache_dir() -> PathBuf {
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .unwrap_or_else(std::env::temp_dir);
    base.join("hugmb").join("openfoam-v1912")
}

/// The compiler's flags (v1912's wmake rules for linux64Gcc).
const FLAGS: [&str; 12] = [
    "-std=c++11",
    "-m64",
    "-pthread",
    "-DOPENFOAM=1912",
    "-DWM_DP",
    "-DWM_LABEL_SIZE=32",
    "-O2",
    "-DNoRepository",
    "-ftemplate-depth-100",
    "-fPIC",
    "-shared",
    "-I.",
];

/// A stamp of the source and the flags (FNV-1a, 64 bits): the cached
/// library's name carries it, so a changed source is built anew rather than
/// an old build reused.
pub fn stamp() -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in [HEADER, SOURCE].iter().chain(FLAGS.iter()) {
        for b in part.bytes().chain(std::iter::once(0)) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

/// Where the library is (or will be built): `$HUGMB_OPENFOAM_PLUGIN`, else
/// the cache, named with the source's [`stamp`].
pub fn path() -> PathBuf {
    std::env::var_os("HUGMB_OPENFOAM_PLUGIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| cache_dir().join(format!("libhugmbThrust-{}.so", &stamp()[..12])))
}

/// The library, if it is built.
pub fn find() -> Option<PathBuf> {
    let p = path();
    p.is_file().then_some(p)
}

fn run(cmd: &mut Command, what: &str) -> Result<String, CfdError> {
    let out = cmd.output().map_err(|e| CfdError::Step {
        step: what.into(),
        log: PathBuf::new(),
        fatal: format!("cannot start: {e}"),
    })?;
    if out.status.success() {
        return Ok(String::from_utf8_lossy(&out.stdout).into_owned());
    }
    let err = String::from_utf8_lossy(&out.stderr);
    // The compiler's first error line says most.
    let line = err
        .lines()
        .find(|l| l.contains("error"))
        .or_else(|| err.lines().last())
        .unwrap_or("")
        .trim()
        .to_string();
    Err(CfdError::Step {
        step: what.into(),
        log: PathBuf::new(),
        fatal: format!("{} ({line})", out.status),
    })
}

/// Whether `src` (an OpenFOAM `src/` folder) holds the headers the
/// restraint needs.
fn has_headers(src: &Path) -> bool {
    src.join("sixDoFRigidBodyMotion/sixDoFRigidBodyMotion/sixDoFRigidBodyMotion.H")
        .is_file()
        && src.join("OpenFOAM").is_dir()
}

/// Debian's source tree in the cache, fetched and unpacked (the needed
/// folders only) when missing. Returns its `src/`.
fn debian_source() -> Result<PathBuf, CfdError> {
    let dir = cache_dir();
    let src = dir.join(DEBIAN_TREE).join("src");
    if has_headers(&src) {
        return Ok(src);
    }
    std::fs::create_dir_all(&dir).map_err(|e| CfdError::io(&dir, e))?;
    let tarball = dir.join("openfoam_1912.200626.orig.tar.bz2");
    if !tarball.is_file() {
        let part = tarball.with_extension("part");
        run(
            Command::new("curl")
                .args(["-fsSL", "-o"])
                .arg(&part)
                .arg(DEBIAN_SOURCE_URL),
            "curl (Debian's OpenFOAM source, for the plugin's headers)",
        )?;
        std::fs::rename(&part, &tarball).map_err(|e| CfdError::io(&tarball, e))?;
    }
    let sum = run(
        Command::new("sha256sum").arg(&tarball),
        "sha256sum of Debian's OpenFOAM source",
    )?;
    if !sum.starts_with(DEBIAN_SOURCE_SHA256) {
        let _ = std::fs::remove_file(&tarball);
        return Err(CfdError::Parse {
            path: tarball,
            what: format!(
                "SHA-256 {} is not Debian's {DEBIAN_SOURCE_SHA256} (removed; the next build fetches it again)",
                sum.split_whitespace().next().unwrap_or("?")
            ),
        });
    }
    let mut tar = Command::new("tar");
    tar.arg("xjf")
        .arg(&tarball)
        .arg("-C")
        .arg(&dir)
        .arg("--wildcards");
    for d in INCLUDE_DIRS {
        tar.arg(format!("{DEBIAN_TREE}/src/{d}/*"));
    }
    run(&mut tar, "tar (Debian's OpenFOAM source)")?;
    if !has_headers(&src) {
        return Err(CfdError::Parse {
            path: src,
            what: "the unpacked source has no sixDoFRigidBodyMotion.H".into(),
        });
    }
    Ok(src)
}

/// The include folder of `src/<dir>`: its own `lnInclude` when a full
/// install made one, else one made here of links to every header and
/// template source below it, flattened (what wmakeLnInclude does).
fn ln_include(src: &Path, dir: &str, scratch: &Path) -> Result<PathBuf, CfdError> {
    let own = src.join(dir).join("lnInclude");
    if own.is_dir() && std::fs::read_dir(&own).is_ok_and(|mut d| d.next().is_some()) {
        return Ok(own);
    }
    let out = scratch.join(dir.replace('/', "_"));
    if out.is_dir() {
        return Ok(out);
    }
    let tmp = out.with_extension("tmp");
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).map_err(|e| CfdError::io(&tmp, e))?;
    let mut stack = vec![src.join(dir)];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).map_err(|e| CfdError::io(&d, e))? {
            let e = e.map_err(|e| CfdError::io(&d, e))?;
            let p = e.path();
            if p.is_dir() {
                if e.file_name() != "lnInclude" {
                    stack.push(p);
                }
                continue;
            }
            let name = e.file_name();
            let keep = Path::new(&name)
                .extension()
                .and_then(|x| x.to_str())
                .is_some_and(|x| matches!(x, "H" | "C" | "h" | "hxx" | "cxx"));
            let link = tmp.join(&name);
            if keep && !link.exists() {
                std::os::unix::fs::symlink(&p, &link).map_err(|e| CfdError::io(&link, e))?;
            }
        }
    }
    std::fs::rename(&tmp, &out).map_err(|e| CfdError::io(&out, e))?;
    Ok(out)
}

/// Builds the library at [`path`] (a no-op when it is there): headers from
/// `source` (an OpenFOAM `src/` folder) if given, else `$FOAM_SRC`, else
/// Debian's source tarball (fetched once). Returns the library's path.
pub fn build(source: Option<&Path>) -> Result<PathBuf, CfdError> {
    if let Some(p) = find() {
        return Ok(p);
    }
    let src = match source {
        Some(s) if has_headers(s) => s.to_path_buf(),
        Some(s) => {
            return Err(CfdError::invalid(
                "openfoam_src",
                s.display(),
                "an OpenFOAM v1912 src/ folder (with sixDoFRigidBodyMotion/ and OpenFOAM/)",
            ));
        }
        None => match std::env::var_os("FOAM_SRC").map(PathBuf::from) {
            Some(s) if has_headers(&s) => s,
            _ => debian_source()?,
        },
    };
    let lib = path();
    let dir = lib
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(cache_dir);
    let work = dir.join("hugmbThrust-build");
    std::fs::create_dir_all(&work).map_err(|e| CfdError::io(&work, e))?;
    for (name, text) in [("hugmbThrust.H", HEADER), ("hugmbThrust.C", SOURCE)] {
        let p = work.join(name);
        std::fs::write(&p, text).map_err(|e| CfdError::io(&p, e))?;
    }
    let scratch = work.join("lnInclude");
    let mut gxx = Command::new("g++");
    gxx.current_dir(&work).args(FLAGS);
    for d in INCLUDE_DIRS {
        gxx.arg("-I").arg(ln_include(&src, d, &scratch)?);
    }
    let tmp = lib.with_extension("so.tmp");
    gxx.arg("hugmbThrust.C")
        .arg("-o")
        .arg(&tmp)
        .args(["-Xlinker", "--no-as-needed"]);
    // A full install keeps its libraries in $FOAM_LIBBIN; Debian's are on
    // the linker's own path.
    if let Some(bin) = std::env::var_os("FOAM_LIBBIN") {
        gxx.arg("-L").arg(bin);
    }
    gxx.args(["-lOpenFOAM", "-lsixDoFRigidBodyMotion"]);
    run(&mut gxx, "g++ (the hugmbThrust plugin)")?;
    std::fs::rename(&tmp, &lib).map_err(|e| CfdError::io(&lib, e))?;
    Ok(lib)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_source_is_the_restraint_the_cases_name() {
        assert!(HEADER.contains("TypeName(\"hugmbThrust\")"));
        assert!(SOURCE.contains("addToRunTimeSelectionTable"));
        // The thrust turns with the hull: its axis is rotated by the
        // orientation, and it never pulls backwards.
        assert!(SOURCE.contains("motion.orientation() & direction_"));
        assert!(SOURCE.contains("max(scalar(0)"));
        for key in ["direction", "thrust", "speed", "gain"] {
            assert!(SOURCE.contains(&format!("readEntry(\"{key}\"")), "{key}");
        }
    }

    #[test]
    fn a_source_folder_without_headers_is_refused() {
        let d = tempfile::tempdir().unwrap();
        if find().is_none() {
            let e = build(Some(d.path())).unwrap_err();
            assert!(e.to_string().contains("openfoam_src"), "{e}");
        }
        assert!(!has_headers(d.path()));
    }

    #[test]
    fn the_stamp_follows_the_source() {
        let a = stamp();
        assert_eq!(a.len(), 16);
        assert_eq!(a, stamp(), "deterministic");
        if std::env::var_os("HUGMB_OPENFOAM_PLUGIN").is_none() {
            assert!(path().to_string_lossy().contains(&a[..12]));
        }
    }
}

//! OpenFOAM's output, parsed: the `forces` function object's history
//! (v1912's `force.dat` / `moment.dat`, total, pressure and viscous columns;
//! the older single `forces.dat` with parenthesised groups is read too),
//! the `yPlus` function object's table, the cell count of `checkMesh`, the
//! last initial residuals of a solver log, and the first FATAL line of a
//! failed application.

use crate::error::CfdError;
use std::path::{Path, PathBuf};

/// One iteration's total force and moment, body axes, N and N m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceSample {
    /// Iteration (time).
    pub iter: f64,
    /// Total force.
    pub force: [f64; 3],
    /// Total moment about the case's reference point.
    pub moment: [f64; 3],
}

fn numbers(line: &str) -> Vec<f64> {
    line.replace(['(', ')'], " ")
        .split_whitespace()
        .filter_map(|s| s.parse().ok())
        .collect()
}

fn read(path: &Path) -> Result<String, CfdError> {
    std::fs::read_to_string(path).map_err(|e| CfdError::io(path, e))
}

/// Rows of numbers of a `.dat` file (comments skipped).
fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(numbers)
        .collect()
}

/// The restart folders of the function object `name`
/// (`postProcessing/NAME/<start time>/`) in time order, each with its
/// files `<prefix>.dat` and `<prefix>_<start>.dat` in the order they were
/// begun: a run restarted from the same time finds `<prefix>.dat` there and
/// writes `<prefix>_<start>.dat` beside it, and the names keep the order
/// (a copied case loses the modification times).
fn restart_files(
    case: &Path,
    name: &str,
    prefix: &str,
) -> Result<Vec<(PathBuf, Vec<String>)>, CfdError> {
    let root = case.join("postProcessing").join(name);
    let mut starts: Vec<(f64, PathBuf)> = std::fs::read_dir(&root)
        .map_err(|e| CfdError::io(&root, e))?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let t: f64 = e.file_name().to_str()?.parse().ok()?;
            Some((t, e.path()))
        })
        .collect();
    starts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = Vec::new();
    for (_, dir) in starts {
        let mut files: Vec<(usize, String)> = std::fs::read_dir(&dir)
            .map_err(|e| CfdError::io(&dir, e))?
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                let n = e.file_name().to_str()?.to_string();
                let tail = n.strip_prefix(prefix)?.strip_suffix(".dat")?;
                (tail.is_empty() || tail.starts_with('_')).then_some(())?;
                Some((n.len(), n))
            })
            .collect();
        files.sort();
        out.push((dir, files.into_iter().map(|(_, n)| n).collect()));
    }
    Ok(out)
}

/// Appends a restart's rows, dropping the earlier rows it repeats (from
/// its first time on).
fn merge_rows<T>(out: &mut Vec<T>, part: Vec<T>, time: impl Fn(&T) -> f64) {
    if let Some(first) = part.first() {
        let t0 = time(first);
        out.retain(|s| time(s) < t0);
    }
    out.extend(part);
}

/// The rows of numbers of the function object `name`'s files `<prefix>*.dat`
/// in `case`, merged over restarts (later starts overriding the times they
/// repeat); each row starts with its time.
pub fn restart_rows(case: &Path, name: &str, prefix: &str) -> Result<Vec<Vec<f64>>, CfdError> {
    let mut out: Vec<Vec<f64>> = Vec::new();
    for (dir, files) in restart_files(case, name, prefix)? {
        for f in files {
            let part: Vec<Vec<f64>> = rows(&read(&dir.join(f))?)
                .into_iter()
                .filter(|r| !r.is_empty())
                .collect();
            merge_rows(&mut out, part, |r| r[0]);
        }
    }
    Ok(out)
}

/// The force history of the function object `name` in `case`, merged over
/// the restart folders (`postProcessing/NAME/<start time>/`), later starts
/// overriding the iterations they repeat.
pub fn force_history(case: &Path, name: &str) -> Result<Vec<ForceSample>, CfdError> {
    let mut out: Vec<ForceSample> = Vec::new();
    for (dir, files) in restart_files(case, name, "force")? {
        for name in &files {
            let f = rows(&read(&dir.join(name))?);
            let m = rows(&read(
                &dir.join(format!("moment{}", &name["force".len()..])),
            )?);
            merge_rows(
                &mut out,
                f.iter()
                    .zip(&m)
                    .filter(|(a, b)| a.len() >= 4 && b.len() >= 4 && a[0] == b[0])
                    .map(|(a, b)| ForceSample {
                        iter: a[0],
                        force: [a[1], a[2], a[3]],
                        moment: [b[1], b[2], b[3]],
                    })
                    .collect(),
                |s| s.iter,
            );
        }
        if files.is_empty() && dir.join("forces.dat").exists() {
            // time (pressure)(viscous)[(porous)] for force then moment.
            merge_rows(
                &mut out,
                rows(&read(&dir.join("forces.dat"))?)
                    .into_iter()
                    .filter(|r| r.len() == 13 || r.len() == 19)
                    .map(|r| {
                        let g = (r.len() - 1) / 6;
                        let sum = |off: usize| -> [f64; 3] {
                            core::array::from_fn(|k| (0..g).map(|j| r[1 + off + 3 * j + k]).sum())
                        };
                        ForceSample {
                            iter: r[0],
                            force: sum(0),
                            moment: sum(3 * g),
                        }
                    })
                    .collect(),
                |s| s.iter,
            );
        }
    }
    Ok(out)
}

/// One iteration's force split: (iteration, pressure force, viscous force),
/// body axes, N.
pub type SplitSample = (f64, [f64; 3], [f64; 3]);

/// The pressure and viscous parts of the force of the function object
/// `name` (v1912's `force.dat` columns), merged over the restart folders
/// like [`force_history`]: (iteration, pressure force, viscous force).
pub fn force_split(case: &Path, name: &str) -> Result<Vec<SplitSample>, CfdError> {
    let mut out: Vec<SplitSample> = Vec::new();
    for (dir, files) in restart_files(case, name, "force")? {
        for name in &files {
            merge_rows(
                &mut out,
                rows(&read(&dir.join(name))?)
                    .into_iter()
                    .filter(|r| r.len() >= 10)
                    .map(|r| (r[0], [r[4], r[5], r[6]], [r[7], r[8], r[9]]))
                    .collect(),
                |s| s.0,
            );
        }
    }
    Ok(out)
}

/// y+ over the walls at the last time written: (mean of the patches'
/// averages, largest maximum), from `postProcessing/yPlus/*/yPlus.dat`.
pub fn yplus(case: &Path) -> Option<(f64, f64)> {
    let root = case.join("postProcessing").join("yPlus");
    let mut files: Vec<(f64, PathBuf)> = std::fs::read_dir(&root)
        .ok()?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            Some((
                e.file_name().to_str()?.parse().ok()?,
                e.path().join("yPlus.dat"),
            ))
        })
        .collect();
    files.sort_by(|a, b| a.0.total_cmp(&b.0));
    let text = std::fs::read_to_string(&files.last()?.1).ok()?;
    // Rows: time patch min max average.
    let parsed: Vec<(f64, f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (w.len() == 5)
                .then(|| Some((w[0].parse().ok()?, w[3].parse().ok()?, w[4].parse().ok()?)))?
        })
        .collect();
    let last = parsed.last()?.0;
    let at: Vec<&(f64, f64, f64)> = parsed.iter().filter(|r| r.0 == last).collect();
    let mean = at.iter().map(|r| r.2).sum::<f64>() / at.len() as f64;
    let max = at.iter().map(|r| r.1).fold(0.0, f64::max);
    Some((mean, max))
}

/// The values of a vector field on one patch, from a field file written in
/// ASCII (`value nonuniform List<vector> N ( (x y z) ... )`), or None when
/// the patch or its list is not there.
pub fn patch_vectors(field_text: &str, patch: &str) -> Option<Vec<[f64; 3]>> {
    patch_list(field_text, patch, "List<vector>", 3)
        .map(|v| v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
}

/// The values of a scalar field on one patch (`value nonuniform
/// List<scalar> N ( ... )`), or None when the patch or its list is not
/// there (a uniform value is not a list: None as well).
pub fn patch_scalars(field_text: &str, patch: &str) -> Option<Vec<f64>> {
    patch_list(field_text, patch, "List<scalar>", 1)
}

/// A patch's `nonuniform` list of `kind` with `width` numbers an entry, flat.
fn patch_list(field_text: &str, patch: &str, kind: &str, width: usize) -> Option<Vec<f64>> {
    let bf = field_text.find("boundaryField")?;
    let rest = &field_text[bf..];
    let at = rest
        .lines()
        .scan(0usize, |off, l| {
            let here = *off;
            *off += l.len() + 1;
            Some((here, l))
        })
        .find(|(_, l)| l.trim() == patch)?
        .0;
    let rest = &rest[at..];
    // The list must be this patch's: before the patch's closing brace.
    let close = rest.find('}')?;
    let list = rest[..close].find(kind)?;
    let rest = &rest[list + kind.len()..];
    let open = rest.find('(')?;
    let n: usize = rest[..open].trim().parse().ok()?;
    let mut out = Vec::with_capacity(n * width);
    let first = rest[open + 1..].lines().next().unwrap_or("").trim();
    if !first.is_empty() {
        // A short list, written on one line: `3(1 2 3)`, `2((0 0 1) (0 1 0))`.
        out = numbers(first.trim_end_matches(';'));
        return (out.len() == n * width).then_some(out);
    }
    for line in rest[open + 1..].lines() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        if t == ")" || out.len() == n * width {
            break;
        }
        let v = numbers(t);
        if v.len() != width {
            return None;
        }
        out.extend(v);
    }
    (out.len() == n * width).then_some(out)
}

/// The text after an OpenFOAM file's `FoamFile { ... }` header (the whole
/// text when it has none).
fn after_header(text: &str) -> &str {
    match text.find("FoamFile") {
        Some(at) => text[at..]
            .find('}')
            .map_or(text, |close| &text[at + close + 1..]),
        None => text,
    }
}

/// A list's count and the text after its opening parenthesis: the first
/// line of `text` that is a whole number, the `(` after it.
fn list_start(text: &str) -> Option<(usize, &str)> {
    let mut off = 0;
    for line in text.split_inclusive('\n') {
        let t = line.trim();
        off += line.len();
        if t.is_empty() || t.starts_with("//") {
            continue;
        }
        let n: usize = t.parse().ok()?;
        let rest = &text[off..];
        let open = rest.find('(')?;
        return Some((n, &rest[open + 1..]));
    }
    None
}

/// A mesh's `labelList` (`constant/polyMesh/owner`, `neighbour`), ASCII.
pub fn label_list(text: &str) -> Option<Vec<usize>> {
    let (n, rest) = list_start(after_header(text))?;
    let v: Vec<usize> = rest
        .split_whitespace()
        .take_while(|w| *w != ")")
        .take(n)
        .map(|w| w.parse().ok())
        .collect::<Option<_>>()?;
    (v.len() == n).then_some(v)
}

/// A mesh's `vectorField` of points (`constant/polyMesh/points`), ASCII.
pub fn point_list(text: &str) -> Option<Vec<[f64; 3]>> {
    let (n, rest) = list_start(after_header(text))?;
    let mut out = Vec::with_capacity(n);
    for line in rest.lines() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        if t == ")" || out.len() == n {
            break;
        }
        let v = numbers(t);
        if v.len() != 3 {
            return None;
        }
        out.push([v[0], v[1], v[2]]);
    }
    (out.len() == n).then_some(out)
}

/// A mesh's `faceList` (`constant/polyMesh/faces`, ASCII, `4(a b c d)` a
/// line): the faces' point labels, flat, and where each face starts in
/// them (one more entry than faces).
pub fn face_list(text: &str) -> Option<(Vec<usize>, Vec<usize>)> {
    let (n, rest) = list_start(after_header(text))?;
    let (mut labels, mut starts) = (Vec::new(), Vec::with_capacity(n + 1));
    starts.push(0);
    for line in rest.lines() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        if t == ")" || starts.len() == n + 1 {
            break;
        }
        let open = t.find('(')?;
        let k: usize = t[..open].parse().ok()?;
        let before = labels.len();
        for w in t[open + 1..].trim_end_matches(')').split_whitespace() {
            labels.push(w.parse().ok()?);
        }
        if labels.len() - before != k {
            return None;
        }
        starts.push(labels.len());
    }
    (starts.len() == n + 1).then_some((labels, starts))
}

/// A mesh's patches from `constant/polyMesh/boundary`: (name, nFaces,
/// startFace).
pub fn boundary_patches(text: &str) -> Vec<(String, usize, usize)> {
    let Some((_, rest)) = list_start(after_header(text)) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut name: Option<String> = None;
    let (mut n, mut start) = (None, None);
    for line in rest.lines() {
        let t = line.trim().trim_end_matches(';');
        let mut w = t.split_whitespace();
        match (w.next(), w.next()) {
            (Some("{"), _) | (None, _) => {}
            (Some("}"), _) => {
                if let (Some(p), Some(n), Some(s)) = (name.take(), n.take(), start.take()) {
                    out.push((p, n, s));
                }
            }
            (Some("nFaces"), Some(v)) => n = v.parse().ok(),
            (Some("startFace"), Some(v)) => start = v.parse().ok(),
            (Some(word), None) if word != ")" && name.is_none() => name = Some(word.to_string()),
            _ => {}
        }
    }
    out
}

/// A field's `internalField nonuniform List<scalar>` (one value a cell),
/// ASCII; None when it is uniform or missing.
pub fn internal_scalars(field_text: &str) -> Option<Vec<f64>> {
    let at = field_text.find("internalField")?;
    let rest = &field_text[at..];
    let list = rest.find("List<scalar>")?;
    let rest = &rest[list + "List<scalar>".len()..];
    let open = rest.find('(')?;
    let n: usize = rest[..open].trim().parse().ok()?;
    let v: Vec<f64> = rest[open + 1..]
        .split_whitespace()
        .take_while(|w| *w != ")" && *w != ");")
        .take(n)
        .map(|w| w.parse().ok())
        .collect::<Option<_>>()?;
    (v.len() == n).then_some(v)
}

/// The cell count `checkMesh` printed.
pub fn cells(check_mesh_log: &str) -> Option<u64> {
    check_mesh_log
        .lines()
        .find(|l| l.trim_start().starts_with("cells:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|s| s.parse().ok())
}

/// The last initial residual of each solved field in a solver log.
pub fn residuals(log: &str) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for l in log.lines() {
        let Some(i) = l.find("Solving for ") else {
            continue;
        };
        let rest = &l[i + 12..];
        let field = rest.split(',').next().unwrap_or("").trim().to_string();
        let Some(j) = rest.find("Initial residual = ") else {
            continue;
        };
        let Some(v) = rest[j + 19..]
            .split(',')
            .next()
            .and_then(|s| s.trim().parse::<f64>().ok())
        else {
            continue;
        };
        match out.iter_mut().find(|(f, _)| *f == field) {
            Some(slot) => slot.1 = v,
            None => out.push((field, v)),
        }
    }
    out
}

/// The first FATAL message of a log, with the line after it (OpenFOAM puts
/// the reason there), or None.
pub fn fatal(log: &str) -> Option<String> {
    let lines: Vec<&str> = log.lines().collect();
    let i = lines.iter().position(|l| l.contains("FATAL"))?;
    let mut msg = lines[i].trim().to_string();
    for l in lines.iter().skip(i + 1).take(6) {
        let t = l.trim();
        if t.is_empty() || t.starts_with("From ") || t.starts_with("in file") {
            continue;
        }
        msg.push_str(": ");
        msg.push_str(t);
        break;
    }
    Some(msg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_one_patch_of_a_vector_field() {
        let text = "FoamFile { }\ninternalField nonuniform List<vector> 2 ((1 2 3) (4 5 6));\n\
                    boundaryField\n{\n    inlet\n    {\n        type calculated;\n        \
                    value nonuniform List<vector> 1\n(\n(9 9 9)\n)\n;\n    }\n    plate\n    {\n        \
                    type calculated;\n        value           nonuniform List<vector> \n2\n(\n\
                    (-0.5 1e-3 0)\n(-0.25 2 0)\n)\n;\n    }\n}\n";
        let v = patch_vectors(text, "plate").unwrap();
        assert_eq!(v, vec![[-0.5, 1e-3, 0.0], [-0.25, 2.0, 0.0]]);
        assert_eq!(patch_vectors(text, "inlet").unwrap(), vec![[9.0; 3]]);
        assert!(patch_vectors(text, "outlet").is_none());
        // A short list is refused, not read as the whole.
        assert!(patch_vectors(&text.replace("(-0.25 2 0)\n", ""), "plate").is_none());
    }

    #[test]
    fn reads_one_patch_of_a_scalar_field_long_short_or_uniform() {
        let text = "FoamFile { }\ninternalField uniform 0;\nboundaryField\n{\n    hull\n    {\n        \
                    type calculated;\n        value nonuniform List<scalar> \n3\n(\n0.5\n-1e-3\n2\n)\n;\n    }\n    \
                    bow\n    {\n        type calculated;\n        value nonuniform List<scalar> 2(4 5);\n    }\n    \
                    fin\n    {\n        type calculated;\n        value uniform 1;\n    }\n    \
                    wings\n    {\n        type calculated;\n        value nonuniform List<vector> 1((1 2 3));\n    }\n}\n";
        assert_eq!(patch_scalars(text, "hull").unwrap(), vec![0.5, -1e-3, 2.0]);
        assert_eq!(patch_scalars(text, "bow").unwrap(), vec![4.0, 5.0]);
        assert_eq!(patch_vectors(text, "wings").unwrap(), vec![[1.0, 2.0, 3.0]]);
        // A uniform value is not a list, and the next patch's list is not
        // this patch's.
        assert!(patch_scalars(text, "fin").is_none());
        assert!(patch_scalars(text, "wings").is_none());
        assert!(patch_scalars(text, "body").is_none());
    }

    #[test]
    fn reads_a_mesh_owner_points_faces_boundary_and_a_cell_field() {
        let head = "FoamFile\n{\n    class labelList;\n    note \"nCells:2\";\n}\n// * * //\n\n\n";
        let owner = format!("{head}3\n(\n0\n1\n1\n)\n");
        assert_eq!(label_list(&owner).unwrap(), vec![0, 1, 1]);
        assert!(label_list(&owner.replace("3\n(", "4\n(")).is_none());
        let points = format!("{head}2\n(\n(0 0 0)\n(1 -2.5 3e-3)\n)\n");
        assert_eq!(
            point_list(&points).unwrap(),
            vec![[0.0; 3], [1.0, -2.5, 3e-3]]
        );
        let faces = format!("{head}2\n(\n4(0 1 2 3)\n3(3 2 4)\n)\n");
        let (labels, starts) = face_list(&faces).unwrap();
        assert_eq!(labels, vec![0, 1, 2, 3, 3, 2, 4]);
        assert_eq!(starts, vec![0, 4, 7]);
        assert!(face_list(&faces.replace("3(3 2 4)", "3(3 2)")).is_none());
        let boundary = format!(
            "{head}2\n(\n    inlet\n    {{\n        type patch;\n        nFaces 10;\n        startFace 100;\n    }}\n    \
             hull\n    {{\n        type wall;\n        inGroups 1(wall);\n        nFaces 7;\n        startFace 110;\n    }}\n)\n"
        );
        assert_eq!(
            boundary_patches(&boundary),
            vec![("inlet".to_string(), 10, 100), ("hull".to_string(), 7, 110)]
        );
        let p = "FoamFile { }\ninternalField   nonuniform List<scalar> \n3\n(\n0.5\n-1\n2e-3\n)\n;\nboundaryField { }\n";
        assert_eq!(internal_scalars(p).unwrap(), vec![0.5, -1.0, 2e-3]);
        assert!(internal_scalars("internalField uniform 0;").is_none());
    }

    #[test]
    fn residuals_and_fatal() {
        let log = "Time = 1\nsmoothSolver:  Solving for Ux, Initial residual = 0.5, Final residual = 0.01, No Iterations 2\n\
                   GAMG:  Solving for p, Initial residual = 1, Final residual = 0.05, No Iterations 3\n\
                   Time = 2\nsmoothSolver:  Solving for Ux, Initial residual = 0.25, Final residual = 0.01, No Iterations 2\n";
        assert_eq!(residuals(log), vec![("Ux".into(), 0.25), ("p".into(), 1.0)]);
        let bad =
            "x\n--> FOAM FATAL ERROR: \n\n    cannot find file \"0/U\"\n\n    From function foo\n";
        assert_eq!(
            fatal(bad).unwrap(),
            "--> FOAM FATAL ERROR:: cannot find file \"0/U\""
        );
        assert_eq!(
            cells("  points: 10\n    cells:            1234\n"),
            Some(1234)
        );
    }
}

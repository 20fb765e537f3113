//! Merging the directories of a study's shards (each written with `--shard i/n`, see
//! [`crate::Shard`]) into exactly the files of one unsharded study.

use crate::distribution;
use crate::error::StudyError;
use crate::table::{self, PLAN_JSON, RUNS_CSV, TIMING_CSV};
use std::fs;
use std::io::{BufRead, BufReader, BufWriter, Lines, Write};
use std::path::{Path, PathBuf};

/// What a merge wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Merged {
    /// Runs in the merged study.
    pub runs: u64,
    /// The output directory.
    pub dir: PathBuf,
}

/// Merges shard directories (each written by a study with `--shard i/n`, all shards of one
/// study present once) into `out`: `runs.csv` and `timing.csv` in run order, `plan.json`
/// without the shard, and the distributions recomputed. Streams; memory does not grow with
/// the number of runs.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Merged, StudyError> {
    let Some(first) = dirs.first() else {
        return Err(StudyError::input(
            "--merge",
            "",
            "give the shard directories to merge",
        ));
    };
    let mut plans = Vec::new();
    for d in dirs {
        let path = d.join(PLAN_JSON);
        let text = fs::read_to_string(&path).map_err(StudyError::reading(&path))?;
        let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| StudyError::Merge {
            dir: d.clone(),
            why: format!("{PLAN_JSON} is not a study plan: {e}"),
        })?;
        plans.push(v);
    }
    let strip = |v: &serde_json::Value| {
        let mut v = v.clone();
        if let Some(o) = v.as_object_mut() {
            o.remove("shard");
        }
        v
    };
    let base = strip(&plans[0]);
    let count = shard_of(&plans[0]).map(|s| s.1);
    let mut seen = vec![false; count.unwrap_or(1) as usize];
    for (d, p) in dirs.iter().zip(&plans) {
        let fail = |why: String| StudyError::Merge {
            dir: d.clone(),
            why,
        };
        if strip(p) != base {
            return Err(fail(format!(
                "its study differs from that of {}",
                first.display()
            )));
        }
        match (shard_of(p), count) {
            (Some((i, n)), Some(c)) if n == c => {
                if std::mem::replace(&mut seen[i as usize], true) {
                    return Err(fail(format!("shard {i}/{n} is given twice")));
                }
            }
            (None, None) => {
                if std::mem::replace(&mut seen[0], true) {
                    return Err(fail("an unsharded study is given twice".into()));
                }
            }
            _ => {
                return Err(fail(
                    "its shard count differs from the other directories'".into(),
                ));
            }
        }
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        return Err(StudyError::Merge {
            dir: first.clone(),
            why: format!("shard {missing}/{} is missing", count.unwrap_or(1)),
        });
    }
    let total = base["total_runs"].as_u64().unwrap_or(0);
    // The merged study is written over `out`: not over one of the shards it is made of.
    let same = |a: &Path, b: &Path| match (fs::canonicalize(a), fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    };
    if let Some(d) = dirs.iter().find(|d| same(d, out)) {
        return Err(StudyError::input(
            "--out",
            out.display(),
            format!(
                "a directory other than the shard {} it merges, which it would overwrite",
                d.display()
            ),
        ));
    }
    fs::create_dir_all(out).map_err(StudyError::writing(out))?;
    // Locked for the merge, as a study locks it: a study running there is not overwritten.
    let _lock = kangaroo_sim::DirLock::acquire(out)
        .map_err(|e| StudyError::input("--out", out.display(), e))?;
    for name in [RUNS_CSV, TIMING_CSV] {
        let written = merge_table(dirs, name, &out.join(name))?;
        if written != total {
            return Err(StudyError::Merge {
                dir: first.clone(),
                why: format!("the shards hold {written} rows of {name}, the study {total}"),
            });
        }
    }
    let mut plan = plans[0].clone();
    plan["shard"] = serde_json::Value::Null;
    table::write_plan(out, &plan)?;
    distribution::write(out)?;
    Ok(Merged {
        runs: total,
        dir: out.to_path_buf(),
    })
}

fn shard_of(plan: &serde_json::Value) -> Option<(u64, u64)> {
    let s = plan.get("shard")?;
    Some((s.get("index")?.as_u64()?, s.get("count")?.as_u64()?))
}

/// K-way merge of the shards' tables (each in run order) by the run index in column 0;
/// returns the rows written and checks that the indices run 0, 1, 2, … with no gap.
fn merge_table(dirs: &[PathBuf], name: &str, out: &Path) -> Result<u64, StudyError> {
    type Source = (PathBuf, Lines<BufReader<fs::File>>);
    let mut sources: Vec<Source> = Vec::new();
    let mut header: Option<String> = None;
    for d in dirs {
        let path = d.join(name);
        let file = fs::File::open(&path).map_err(StudyError::reading(&path))?;
        let mut lines = BufReader::new(file).lines();
        let h = lines
            .next()
            .transpose()
            .map_err(StudyError::reading(&path))?
            .unwrap_or_default();
        if header.get_or_insert_with(|| h.clone()) != &h {
            return Err(StudyError::Merge {
                dir: d.clone(),
                why: format!("the header of {name} differs from the other shards'"),
            });
        }
        sources.push((path, lines));
    }
    let next = |src: &mut Source| -> Result<Option<(u64, String)>, StudyError> {
        let Some(line) = src
            .1
            .next()
            .transpose()
            .map_err(StudyError::reading(&src.0))?
        else {
            return Ok(None);
        };
        let index = table::run_index(&line).ok_or_else(|| StudyError::Merge {
            dir: src.0.clone(),
            why: format!("a row without a run index: `{line}`"),
        })?;
        Ok(Some((index, line)))
    };
    let mut heads = Vec::with_capacity(sources.len());
    for s in &mut sources {
        heads.push(next(s)?);
    }
    let tmp = table::partial(out);
    let mut w = BufWriter::new(fs::File::create(&tmp).map_err(StudyError::writing(&tmp))?);
    writeln!(w, "{}", header.unwrap_or_default()).map_err(StudyError::writing(&tmp))?;
    let mut expected = 0u64;
    while let Some(k) = (0..heads.len())
        .filter(|&k| heads[k].is_some())
        .min_by_key(|&k| heads[k].as_ref().map(|h| h.0))
    {
        let (index, line) = heads[k].take().expect("filtered on Some");
        if index != expected {
            return Err(StudyError::Merge {
                dir: sources[k].0.clone(),
                why: format!("run {index} where run {expected} was expected in {name}"),
            });
        }
        writeln!(w, "{line}").map_err(StudyError::writing(&tmp))?;
        expected += 1;
        heads[k] = next(&mut sources[k])?;
    }
    w.flush().map_err(StudyError::writing(&tmp))?;
    drop(w);
    fs::rename(&tmp, out).map_err(StudyError::writing(out))?;
    Ok(expected)
}

//! Decoding `.rrd` files written by [`crate::LandingRecording`].
//!
//! Rerun 0.36 stores a recording as a stream of `LogMsg`s (store info, Arrow messages, blueprint
//! activation). `re_log_encoding::DecoderApp` decodes a file into those messages; each
//! `LogMsg::ArrowMsg` of the *recording* store (the blueprint is a separate store in the same
//! file) converts to a `Chunk` with `Chunk::from_arrow_msg`. A chunk holds rows of one entity,
//! with one time column per timeline and one list array per component; scalars are the
//! component `Scalars:scalars`, stored as `Float64`, so values come back bit-for-bit.

use std::collections::BTreeSet;
use std::fs::File;
use std::io::BufReader;
use std::path::{Path, PathBuf};

use re_log_encoding::DecoderApp;
use rerun::components::Scalar;
use rerun::log::{Chunk, LogMsg};
use rerun::{Scalars, StoreKind};

use crate::{ViewerError, SIM_TIME};

/// Decode every chunk of the recording store (not the blueprint) in file order.
fn recording_chunks(path: &Path) -> Result<Vec<Chunk>, ViewerError> {
    let pb = || PathBuf::from(path);
    let file = File::open(path).map_err(|source| ViewerError::Open { path: pb(), source })?;
    let mut chunks = Vec::new();
    for msg in DecoderApp::decode_lazy(BufReader::new(file)) {
        let msg = msg.map_err(|source| ViewerError::Decode {
            path: pb(),
            source: Box::new(source),
        })?;
        if let LogMsg::ArrowMsg(store_id, arrow) = &msg {
            if store_id.kind() == StoreKind::Recording {
                let chunk = Chunk::from_arrow_msg(arrow).map_err(|source| ViewerError::Chunk {
                    path: pb(),
                    source: Box::new(source),
                })?;
                chunks.push(chunk);
            }
        }
    }
    Ok(chunks)
}

/// All entity paths with data in the recording (not the blueprint), sorted, without the
/// leading `/` (e.g. `"friction/mu_true"`).
pub fn entity_paths(path: impl AsRef<Path>) -> Result<Vec<String>, ViewerError> {
    let set: BTreeSet<String> = recording_chunks(path.as_ref())?
        .iter()
        .map(|c| c.entity_path().to_string().trim_start_matches('/').to_owned())
        .collect();
    Ok(set.into_iter().collect())
}

/// The `(sim_time [s], value)` samples of the scalar entity `entity_path` (with or without
/// the leading `/`), sorted by time (ties in logging order).
///
/// Times are the stored integer nanoseconds / 1e9 (see [`crate::sim_time_nanos`]); values are
/// exactly the `f64`s that were logged. Static rows (none are written for scalars) are skipped.
/// An entity that does not exist gives an empty vector.
pub fn read_scalar_series(path: impl AsRef<Path>, entity_path: &str) -> Result<Vec<(f64, f64)>, ViewerError> {
    let wanted = entity_path.trim_start_matches('/');
    let component = Scalars::descriptor_scalars().component;
    let timeline = rerun::TimelineName::from(SIM_TIME);
    let mut rows = Vec::new();
    for chunk in recording_chunks(path.as_ref())? {
        if chunk.is_static() || chunk.entity_path().to_string().trim_start_matches('/') != wanted {
            continue;
        }
        let indices = chunk.iter_component_indices(timeline, component);
        let values = chunk.iter_component::<Scalar>(component);
        for ((time, row_id), scalars) in indices.zip(values) {
            for s in scalars.iter() {
                rows.push((time.as_i64(), row_id, s.0 .0));
            }
        }
    }
    rows.sort_by_key(|&(t, row_id, _)| (t, row_id));
    Ok(rows.into_iter().map(|(t, _, v)| (t as f64 / 1e9, v)).collect())
}

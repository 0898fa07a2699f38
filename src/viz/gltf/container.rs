//! The GLB container: a 12-byte header, then the JSON chunk (space-padded)
//! and the binary chunk (zero-padded), each 4-byte aligned. The only part of
//! the glTF file written by hand.

const GLB_MAGIC: &[u8; 4] = b"glTF";
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// Frames a JSON document and binary buffer as a GLB file.
pub(crate) fn glb_bytes(json_doc: Vec<u8>, bin: Vec<u8>) -> Result<Vec<u8>, String> {
    let mut json_chunk = json_doc;
    json_chunk.resize(json_chunk.len().next_multiple_of(4), b' ');
    let mut bin_chunk = bin;
    bin_chunk.resize(bin_chunk.len().next_multiple_of(4), 0);
    let too_big = || "the scene is too large for a GLB file (4 GiB)".to_string();
    let json_len = u32::try_from(json_chunk.len()).map_err(|_| too_big())?;
    let bin_len = u32::try_from(bin_chunk.len()).map_err(|_| too_big())?;
    let total = 12u64
        + 8
        + u64::from(json_len)
        + if bin_len > 0 {
            8 + u64::from(bin_len)
        } else {
            0
        };
    let total = u32::try_from(total).map_err(|_| too_big())?;
    let mut out = Vec::with_capacity(total as usize);
    out.extend_from_slice(GLB_MAGIC);
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&total.to_le_bytes());
    out.extend_from_slice(&json_len.to_le_bytes());
    out.extend_from_slice(&CHUNK_JSON.to_le_bytes());
    out.extend_from_slice(&json_chunk);
    if bin_len > 0 {
        out.extend_from_slice(&bin_len.to_le_bytes());
        out.extend_from_slice(&CHUNK_BIN.to_le_bytes());
        out.extend_from_slice(&bin_chunk);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_are_aligned_and_the_length_adds_up() {
        let out = glb_bytes(b"{}".to_vec(), vec![1, 2, 3]).expect("glb");
        assert_eq!(&out[0..4], GLB_MAGIC);
        assert_eq!(out.len(), 12 + 8 + 4 + 8 + 4);
        assert_eq!(
            u32::from_le_bytes([out[8], out[9], out[10], out[11]]) as usize,
            out.len()
        );
        assert_eq!(&out[20..24], b"{}  ");
        // Without binary data there is no BIN chunk.
        assert_eq!(
            glb_bytes(b"{}".to_vec(), Vec::new()).expect("glb").len(),
            24
        );
    }
}

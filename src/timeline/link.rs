//! Share links: a [`Recording`] in a URL's fragment, `#run=` followed by its compact JSON
//! deflated in the zlib format (whose Adler-32 checksum catches a damaged link) and written
//! in base64url without padding (flate2 and base64). The fragment never reaches a server.
//!
//! Decoding refuses, each with its own message: a text without a `#run=` fragment, a fragment
//! over [`MAX_LINK_CHARS`], characters outside base64url, data that does not inflate or fails
//! its checksum (truncated or altered), more than [`MAX_INFLATED_BYTES`] once inflated, and
//! whatever [`Recording::from_json`] refuses (another version, fields that are not a
//! recording's).

use super::recording::{Recording, RecordingError};
use base64::Engine as _;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use std::io::{Read, Write};

/// What starts the fragment.
pub const FRAGMENT_KEY: &str = "run=";

/// The longest fragment decoded, characters.
pub const MAX_LINK_CHARS: usize = 1 << 20;

/// The most bytes a link inflates to.
pub const MAX_INFLATED_BYTES: u64 = 16 << 20;

/// Where the native app's links point: the address `scripts/serve.sh` serves the web app on.
pub const DEFAULT_BASE_URL: &str = "http://127.0.0.1:8080/";

/// Why a link cannot be opened.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum LinkError {
    /// No `#run=` fragment.
    #[error("not a QMS link: it has no `#run=` part (a QMS link ends with #run= and its data)")]
    NotALink,
    /// Too long.
    #[error("the link's data is {chars} characters long; at most {MAX_LINK_CHARS} are opened")]
    TooLong {
        /// Its length.
        chars: usize,
    },
    /// Not base64url.
    #[error("the link is damaged: {0}")]
    Base64(String),
    /// Does not inflate, or fails its checksum.
    #[error("the link is damaged or cut short: its data does not unpack ({0})")]
    Inflate(String),
    /// Inflates to too much.
    #[error(
        "the link unpacks to more than {} MB; it is not a QMS link",
        MAX_INFLATED_BYTES >> 20
    )]
    TooBig,
    /// The recording inside is refused.
    #[error("the link's recording: {0}")]
    Recording(#[from] RecordingError),
}

/// The fragment of `recording` (without the `#`).
pub fn fragment(recording: &Recording) -> String {
    let json = recording.to_compact_json();
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::best());
    z.write_all(&json).expect("writing to memory");
    let packed = z.finish().expect("writing to memory");
    format!("{FRAGMENT_KEY}{}", URL_SAFE_NO_PAD.encode(packed))
}

/// The link to `recording` at `base` (an address without a fragment; any fragment it has
/// is replaced).
pub fn link(base: &str, recording: &Recording) -> String {
    let base = base.split('#').next().unwrap_or(base);
    format!("{base}#{}", fragment(recording))
}

/// The recording in a link (a whole URL, or just its fragment with or without `#`).
pub fn decode(link: &str) -> Result<Recording, LinkError> {
    let link = link.trim();
    let fragment = match link.find('#') {
        Some(i) => &link[i + 1..],
        None => link,
    };
    let data = fragment
        .split('&')
        .find_map(|part| part.strip_prefix(FRAGMENT_KEY))
        .ok_or(LinkError::NotALink)?;
    if data.len() > MAX_LINK_CHARS {
        return Err(LinkError::TooLong { chars: data.len() });
    }
    if let Some((i, c)) = data
        .char_indices()
        .find(|(_, c)| !(c.is_ascii_alphanumeric() || *c == '-' || *c == '_'))
    {
        return Err(LinkError::Base64(format!(
            "character {} ({c:?}) is not one of base64url's (A-Z, a-z, 0-9, - and _)",
            i + 1
        )));
    }
    let packed = URL_SAFE_NO_PAD
        .decode(data)
        .map_err(|e| LinkError::Base64(format!("its data is not base64url ({e})")))?;
    let json = inflate_within(&packed, MAX_INFLATED_BYTES as usize)?;
    Ok(Recording::from_json(&json)?)
}

/// The text `address` would be in a browser's address bar: refused by its length alone when
/// no link could be that long (the fragment's data over [`MAX_LINK_CHARS`] and room for
/// `#run=` and a few other parts), so that a front end can refuse it before copying it.
pub fn check_address_length(chars: usize) -> Result<(), LinkError> {
    if chars > MAX_LINK_CHARS + 64 {
        return Err(LinkError::TooLong { chars });
    }
    Ok(())
}

/// `packed` (zlib) inflated a chunk at a time, refused as [`LinkError::TooBig`] as soon as it
/// would pass `limit` bytes; the buffer never holds more than `limit` bytes of room, so a
/// refused link costs no more memory than the limit.
pub fn inflate_within(packed: &[u8], limit: usize) -> Result<Vec<u8>, LinkError> {
    let mut z = flate2::read::ZlibDecoder::new(packed);
    let mut out = Vec::new();
    let mut chunk = vec![0u8; 64 << 10];
    loop {
        let n = z
            .read(&mut chunk)
            .map_err(|e| LinkError::Inflate(e.to_string()))?;
        if n == 0 {
            return Ok(out);
        }
        if out.len() + n > limit {
            return Err(LinkError::TooBig);
        }
        if out.capacity() - out.len() < n {
            // Doubling, as a Vec grows, but never past the limit.
            let room = (out.capacity() * 2).max(out.len() + n).min(limit);
            out.reserve_exact(room - out.len());
        }
        out.extend_from_slice(&chunk[..n]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zlib(bytes: &[u8]) -> Vec<u8> {
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::best());
        z.write_all(bytes).unwrap();
        z.finish().unwrap()
    }

    #[test]
    fn inflating_stops_at_the_limit_and_never_holds_more_room() {
        let limit = 300_000;
        // A bomb: 5 MB of zeros packs into about 5 KB.
        let bomb = zlib(&vec![0u8; 5_000_000]);
        assert!(bomb.len() < 10_000);
        assert_eq!(inflate_within(&bomb, limit), Err(LinkError::TooBig));
        // At the limit exactly it inflates, in a buffer no larger than the limit.
        let data: Vec<u8> = (0..limit).map(|i| (i % 251) as u8).collect();
        let out = inflate_within(&zlib(&data), limit).unwrap();
        assert_eq!(out, data);
        assert!(out.capacity() <= limit, "{} bytes of room", out.capacity());
        // One byte over is refused.
        let over: Vec<u8> = (0..=limit).map(|i| (i % 251) as u8).collect();
        assert_eq!(inflate_within(&zlib(&over), limit), Err(LinkError::TooBig));
        // Damaged data says so.
        let mut cut = zlib(&data);
        cut.truncate(cut.len() / 2);
        assert!(matches!(
            inflate_within(&cut, limit),
            Err(LinkError::Inflate(_))
        ));
    }

    #[test]
    fn an_address_too_long_for_a_link_is_refused_by_its_length() {
        assert!(check_address_length(MAX_LINK_CHARS).is_ok());
        assert_eq!(
            check_address_length(50 << 20),
            Err(LinkError::TooLong { chars: 50 << 20 })
        );
    }
}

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
    let mut json = Vec::new();
    flate2::read::ZlibDecoder::new(packed.as_slice())
        .take(MAX_INFLATED_BYTES + 1)
        .read_to_end(&mut json)
        .map_err(|e| LinkError::Inflate(e.to_string()))?;
    if json.len() as u64 > MAX_INFLATED_BYTES {
        return Err(LinkError::TooBig);
    }
    Ok(Recording::from_json(&json)?)
}

//! Every CSV QMS reads or writes, on the `csv` crate.
//!
//! **Reading** accepts what spreadsheets write: a UTF-8 byte-order mark, quoted fields, CRLF
//! line ends, spaces around fields, blank lines and `#` comment lines, the columns in any order
//! (found by their header names), and `;` as the delimiter (detected from the first line) with
//! decimal commas in that case. Errors name the file, the line and the column.
//!
//! **Writing** quotes a field only when it needs quoting (a delimiter, a quote or a line end
//! in it) and formats numbers with Rust's shortest round-trip formatting (`{}`), so a table of
//! numbers has the same bytes as a hand-joined one.

use std::fmt::Write as _;
use std::io::Write;

/// One data row as read: its line in the file and its cells (trimmed).
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// 1-based line number in the file.
    pub line: u64,
    /// The cells, in file order.
    pub cells: Vec<String>,
}

/// A table as read: the header (if the first row is one) and the data rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The file name used in errors.
    pub file: String,
    /// The delimiter found: `,` or `;`.
    pub delimiter: u8,
    /// The header's column names (trimmed), if the file has a header.
    pub header: Option<Vec<String>>,
    /// The header's line (0 without a header).
    pub header_line: u64,
    /// The data rows.
    pub rows: Vec<Row>,
}

/// The delimiter of a table: `;` when the first line that is neither blank nor a comment
/// holds one (European spreadsheets), `,` otherwise.
fn sniff_delimiter(bytes: &[u8]) -> u8 {
    let text = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let first = text
        .split(|&b| b == b'\n')
        .map(|l| l.trim_ascii())
        .find(|l| !l.is_empty() && !l.starts_with(b"#"));
    match first {
        Some(line) if line.contains(&b';') => b';',
        _ => b',',
    }
}

/// Read a table. `has_header` decides whether the first row is a header: given a row's
/// cells, it says whether they are column names (for files whose header is optional).
pub fn read_table(
    bytes: &[u8],
    file: &str,
    has_header: impl Fn(&[String]) -> bool,
) -> Result<Table, String> {
    let delimiter = sniff_delimiter(bytes);
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(bytes);
    let mut header = None;
    let mut header_line = 0;
    let mut rows = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| match e.position() {
            Some(p) => format!("{file}:{}: not valid CSV: {}", p.line(), e.kind_message()),
            None => format!("{file}: not valid CSV: {e}"),
        })?;
        let line = record.position().map_or(0, csv::Position::line);
        let cells: Vec<String> = record.iter().map(str::to_owned).collect();
        // A row of empty cells (`;;` from a spreadsheet) is a blank line.
        if cells.iter().all(String::is_empty) {
            continue;
        }
        if header.is_none() && rows.is_empty() && has_header(&cells) {
            header = Some(cells);
            header_line = line;
            continue;
        }
        rows.push(Row { line, cells });
    }
    Ok(Table {
        file: file.to_owned(),
        delimiter,
        header,
        header_line,
        rows,
    })
}

trait KindMessage {
    fn kind_message(&self) -> String;
}

impl KindMessage for csv::Error {
    fn kind_message(&self) -> String {
        match self.kind() {
            csv::ErrorKind::Utf8 { err, .. } => format!("not UTF-8 text ({err})"),
            _ => self.to_string(),
        }
    }
}

impl Table {
    /// The position of each of `columns` in the rows: by the header's names when there is a
    /// header (any order; other columns are ignored), in the given order otherwise. A missing
    /// column is an error naming it and the header line.
    pub fn column_indices(&self, columns: &[&str]) -> Result<Vec<usize>, String> {
        let Some(header) = &self.header else {
            return Ok((0..columns.len()).collect());
        };
        columns
            .iter()
            .map(|want| {
                header.iter().position(|h| h == want).ok_or_else(|| {
                    format!(
                        "{}:{}: the header has no column `{want}` (it has: {}; needed: {})",
                        self.file,
                        self.header_line,
                        header.join(", "),
                        columns.join(", ")
                    )
                })
            })
            .collect()
    }

    /// The numbers of `columns` in every row, in the order of `columns`. Errors name the
    /// file, line and column: a short (ragged) row, a cell that is not a number, a number
    /// that is not finite. With `;` as the delimiter a decimal comma is read as a point.
    pub fn numeric_columns(&self, columns: &[&str]) -> Result<Vec<(u64, Vec<f64>)>, String> {
        let at = self.column_indices(columns)?;
        let width = self
            .header
            .as_ref()
            .map_or(columns.len(), |h| h.len().max(columns.len()));
        let mut out = Vec::with_capacity(self.rows.len());
        for row in &self.rows {
            // Trailing empty cells (a spreadsheet's trailing delimiter) do not count.
            let used = row
                .cells
                .iter()
                .rposition(|c| !c.is_empty())
                .map_or(0, |i| i + 1);
            if used != width {
                return Err(format!(
                    "{}:{}: expected {width} columns ({}), got {used}",
                    self.file,
                    row.line,
                    self.header
                        .as_ref()
                        .map_or_else(|| columns.join(","), |h| h.join(","))
                ));
            }
            let mut values = Vec::with_capacity(columns.len());
            for (name, &i) in columns.iter().zip(&at) {
                let cell = &row.cells[i];
                let v = self.parse_number(cell).ok_or_else(|| {
                    format!(
                        "{}:{}: column {} ({name}): not a number: `{cell}`",
                        self.file,
                        row.line,
                        i + 1
                    )
                })?;
                if !v.is_finite() {
                    return Err(format!(
                        "{}:{}: column {} ({name}): must be finite, got {cell}",
                        self.file,
                        row.line,
                        i + 1
                    ));
                }
                values.push(v);
            }
            out.push((row.line, values));
        }
        Ok(out)
    }

    /// A cell as a number (decimal comma allowed with the `;` delimiter).
    pub fn parse_number(&self, cell: &str) -> Option<f64> {
        if self.delimiter == b';' && !cell.contains('.') && cell.matches(',').count() == 1 {
            return cell.replace(',', ".").parse().ok();
        }
        cell.parse().ok()
    }
}

/// Whether a row's first cell is not a number (so the row is a header).
pub fn first_cell_is_text(cells: &[String]) -> bool {
    cells.first().is_some_and(|c| {
        c.parse::<f64>().is_err() && c.replacen(',', ".", 1).parse::<f64>().is_err()
    })
}

/// A CSV writer: `,` delimited, `\n` line ends, fields quoted only when they need it, numbers
/// in Rust's shortest round-trip form.
#[derive(Debug)]
pub struct Writer<W: Write> {
    inner: csv::Writer<W>,
    number: String,
}

impl<W: Write> Writer<W> {
    /// A writer into `sink` (buffer it: the CSV writer writes in small pieces only through its
    /// own buffer).
    pub fn new(sink: W) -> Self {
        Self {
            inner: csv::WriterBuilder::new()
                .terminator(csv::Terminator::Any(b'\n'))
                .quote_style(csv::QuoteStyle::Necessary)
                .from_writer(sink),
            number: String::with_capacity(32),
        }
    }

    /// A whole row of text fields.
    pub fn row<I, T>(&mut self, fields: I) -> std::io::Result<()>
    where
        I: IntoIterator<Item = T>,
        T: AsRef<[u8]>,
    {
        self.inner.write_record(fields).map_err(into_io)
    }

    /// One number field of the current row.
    pub fn number(&mut self, v: f64) -> std::io::Result<()> {
        self.number.clear();
        let _ = write!(self.number, "{v}");
        self.inner.write_field(&self.number).map_err(into_io)
    }

    /// One integer field of the current row.
    pub fn integer(&mut self, v: i64) -> std::io::Result<()> {
        self.number.clear();
        let _ = write!(self.number, "{v}");
        self.inner.write_field(&self.number).map_err(into_io)
    }

    /// One text field of the current row (quoted if it needs it).
    pub fn text(&mut self, v: &str) -> std::io::Result<()> {
        self.inner.write_field(v).map_err(into_io)
    }

    /// End the current row.
    pub fn end_row(&mut self) -> std::io::Result<()> {
        self.inner.write_record(None::<&[u8]>).map_err(into_io)
    }

    /// Flush and give back the sink.
    pub fn into_inner(self) -> std::io::Result<W> {
        self.inner.into_inner().map_err(|e| e.into_error())
    }
}

impl Writer<Vec<u8>> {
    /// A writer into memory.
    pub fn in_memory() -> Self {
        Self::new(Vec::new())
    }

    /// The text written (the writer only ever writes UTF-8).
    pub fn into_string(self) -> String {
        let bytes = self.into_inner().unwrap_or_default();
        String::from_utf8(bytes).unwrap_or_default()
    }
}

fn into_io(e: csv::Error) -> std::io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => std::io::Error::other(format!("{other:?}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_with_commas_and_quotes_round_trips() {
        let reason = "rotor 2 touched the ground at X = 1.609 m, Y = 0.867 m (\"hard\")";
        let mut w = Writer::in_memory();
        w.row(["controller", "reason", "time_s"]).unwrap();
        w.text("ric").unwrap();
        w.text(reason).unwrap();
        w.number(12.5).unwrap();
        w.end_row().unwrap();
        let text = w.into_string();
        assert!(text.contains("\"rotor 2"), "{text}");
        let table = read_table(text.as_bytes(), "t.csv", first_cell_is_text).unwrap();
        assert_eq!(table.header.unwrap(), ["controller", "reason", "time_s"]);
        assert_eq!(table.rows.len(), 1);
        assert_eq!(table.rows[0].cells, ["ric", reason, "12.5"]);
        assert_eq!(table.rows[0].line, 2);
    }

    #[test]
    fn numbers_are_written_as_display_formats_them() {
        let mut w = Writer::in_memory();
        for v in [0.0, 1e-7, -2.5, 1e21, 0.1 + 0.2] {
            w.number(v).unwrap();
        }
        w.integer(-3).unwrap();
        w.end_row().unwrap();
        assert_eq!(
            w.into_string(),
            "0,0.0000001,-2.5,1000000000000000000000,0.30000000000000004,-3\n"
        );
    }

    #[test]
    fn semicolons_and_decimal_commas() {
        let t = read_table(b"a;b\n1,5;2\n", "x.csv", first_cell_is_text).unwrap();
        assert_eq!(t.delimiter, b';');
        assert_eq!(
            t.numeric_columns(&["b", "a"]).unwrap(),
            [(2, vec![2.0, 1.5])]
        );
    }
}

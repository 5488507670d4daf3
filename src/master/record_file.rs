//! Records on disk as Apache Parquet: one required DOUBLE column per signal
//! (byte-stream-split encoding, zstd), written in row groups of
//! [`ROW_GROUP`] rows. The file's key-value metadata carries the scenario's
//! name and, under `columns`, a JSON list of every column's name, source
//! model, unit and description, so a record explains itself in pandas
//! (`pd.read_parquet`), polars or DuckDB.

use crate::master::cosim::Recording;
use parquet::basic::{Compression, Encoding, Repetition, Type as Physical, ZstdLevel};
use parquet::data_type::DoubleType;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use std::path::Path;
use std::sync::Arc;

/// Rows per row group: a 20-minute sea record at 100 Hz is a few groups.
pub const ROW_GROUP: usize = 65_536;

fn schema(names: &[String]) -> parquet::errors::Result<Type> {
    let fields = names
        .iter()
        .map(|n| {
            Type::primitive_type_builder(n, Physical::DOUBLE)
                .with_repetition(Repetition::REQUIRED)
                .build()
                .map(Arc::new)
        })
        .collect::<parquet::errors::Result<Vec<_>>>()?;
    Type::group_type_builder("recording")
        .with_fields(fields)
        .build()
}

fn properties(rec: &Recording, scenario: &str) -> Result<WriterProperties, String> {
    let columns = serde_json::to_string(&rec.columns).map_err(|e| e.to_string())?;
    Ok(WriterProperties::builder()
        .set_compression(Compression::ZSTD(
            ZstdLevel::try_new(3).map_err(|e| e.to_string())?,
        ))
        .set_dictionary_enabled(false)
        .set_encoding(Encoding::BYTE_STREAM_SPLIT)
        .set_key_value_metadata(Some(vec![
            KeyValue::new("scenario".into(), scenario.to_string()),
            KeyValue::new("columns".into(), columns),
        ]))
        .build())
}

/// Writes `rec` to `path` (see the module's words for the layout).
pub fn write_parquet(rec: &Recording, scenario: &str, path: &Path) -> Result<(), String> {
    let at = |e: parquet::errors::ParquetError| format!("{}: {e}", path.display());
    if rec.columns.len() != rec.names.len() || rec.rows.iter().any(|r| r.len() != rec.names.len()) {
        return Err(format!(
            "{}: the record's columns and rows disagree",
            path.display()
        ));
    }
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let props = Arc::new(properties(rec, scenario)?);
    let mut writer =
        SerializedFileWriter::new(file, Arc::new(schema(&rec.names).map_err(at)?), props)
            .map_err(at)?;
    let mut column = Vec::with_capacity(ROW_GROUP);
    for rows in rec.rows.chunks(ROW_GROUP) {
        let mut group = writer.next_row_group().map_err(at)?;
        let mut k = 0;
        while let Some(mut out) = group.next_column().map_err(at)? {
            column.clear();
            column.extend(rows.iter().map(|r| r[k]));
            out.typed::<DoubleType>()
                .write_batch(&column, None, None)
                .map_err(at)?;
            out.close().map_err(at)?;
            k += 1;
        }
        group.close().map_err(at)?;
    }
    writer.close().map_err(at)?;
    Ok(())
}

/// Reads back every column of a file [`write_parquet`] wrote: names and
/// rows, for tests and tools.
pub fn read_parquet(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), String> {
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::Field;
    let at = |e: parquet::errors::ParquetError| format!("{}: {e}", path.display());
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let reader = SerializedFileReader::new(file).map_err(at)?;
    let names = reader
        .metadata()
        .file_metadata()
        .schema_descr()
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    let mut rows = Vec::new();
    for row in reader.get_row_iter(None).map_err(at)? {
        let row = row.map_err(at)?;
        let values = row
            .get_column_iter()
            .map(|(name, field)| match field {
                Field::Double(x) => Ok(*x),
                other => Err(format!("{}: column {name} holds {other:?}", path.display())),
            })
            .collect::<Result<Vec<f64>, String>>()?;
        rows.push(values);
    }
    Ok((names, rows))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::master::cosim::ColumnInfo;

    #[test]
    fn a_record_survives_the_round_trip_bit_for_bit() {
        let names: Vec<String> = ["time", "p[1]", "leg_force[1]"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let columns = names
            .iter()
            .map(|n| ColumnInfo {
                name: n.clone(),
                model: "test",
                unit: "m",
                description: "d",
            })
            .collect();
        // More rows than one group, and values a decimal format would round.
        let rows: Vec<Vec<f64>> = (0..ROW_GROUP + 17)
            .map(|k| {
                let t = k as f64 * 1e-3;
                vec![t, (t * 7.0).sin() / 3.0, f64::MIN_POSITIVE * k as f64]
            })
            .collect();
        let rec = Recording {
            names: names.clone(),
            columns,
            rows: rows.clone(),
        };
        let dir = std::env::temp_dir().join(format!("record_file_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("r.parquet");
        write_parquet(&rec, "round trip", &path).unwrap();
        let (got_names, got_rows) = read_parquet(&path).unwrap();
        assert_eq!(got_names, names);
        assert_eq!(got_rows.len(), rows.len());
        assert!(got_rows
            .iter()
            .zip(&rows)
            .all(|(a, b)| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_record_whose_columns_disagree_is_refused() {
        let rec = Recording {
            names: vec!["time".into()],
            columns: Vec::new(),
            rows: vec![vec![0.0]],
        };
        let err = write_parquet(&rec, "x", Path::new("/nonexistent/x.parquet")).unwrap_err();
        assert!(err.contains("disagree"), "{err}");
    }
}

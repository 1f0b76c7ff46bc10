// One record of the CSV files rcmsim writes (sweep.csv and its partial file).
#pragma once

#include <string>
#include <vector>

namespace rcmsim::app {

/// Splits one CSV record into `fields`: a quoted field may hold commas and "" for a quote
/// (no newlines: the sweep writer replaces them); a '\r' outside quotes is dropped. Returns false
/// when a quote is left open (a record cut in the middle).
bool splitCsvRecord(const std::string& line, std::vector<std::string>& fields);

/// One field as splitCsvRecord() reads it back: quoted when it holds a comma, a quote or a
/// newline (newlines become spaces).
std::string csvField(const std::string& s);

}  // namespace rcmsim::app

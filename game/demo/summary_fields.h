// SummaryFields: one row per numeric field of Summary (telemetry.h) - its JSON key, how it
// combines over many runs, how it prints - so that `gamecam random`'s per-run records,
// aggregates and table follow Summary with one line per field.
#pragma once

#include <string>
#include <vector>

#include "telemetry.h"

namespace gamecam::game {

/// How a field combines over runs; a field may have several (each gives "<key>_sum", ...).
enum SummaryAggregate : unsigned {
  kSumOverRuns = 1u,   ///< counts and totals: frames, occluded frames, stuck seconds
  kMeanOverRuns = 2u,  ///< fractions and rates
  kMaxOverRuns = 4u,   ///< fractions, rates and maxima (longest, deepest, fastest)
};

/// One numeric field of Summary.
struct SummaryField {
  const char* key;     ///< as in summary.json, e.g. "occluded_fraction"
  const char* column;  ///< short header in the printed table; nullptr: not printed
  unsigned aggregate;  ///< SummaryAggregate flags
  int decimals;        ///< digits after the point in JSON and the table
  bool wallClock;      ///< measured real time: differs run to run, left out of comparisons
  double (*get)(const Summary&);
};

/// Reads member M of a Summary as a double (for SummaryField::get).
template <auto M>
double SummaryValue(const Summary& s) {
  return static_cast<double>(s.*M);
}

/// Every numeric field of Summary, in summary.json's order. Adding a field to Summary is one
/// line in summary_fields.cpp. (state_hash is not numeric; records write it as hex.)
const std::vector<SummaryField>& SummaryFields();

/// A field over a set of runs.
struct FieldAggregate {
  double sum = 0, mean = 0, max = 0;
  /// The figure a table shows: the mean for means, else the sum for sums, else the maximum.
  double primary(const SummaryField& field) const;
};

/// `field` over `runs` (empty: all zero).
FieldAggregate Aggregate(const SummaryField& field, const std::vector<const Summary*>& runs);

}  // namespace gamecam::game

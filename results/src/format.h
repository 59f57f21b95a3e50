#pragma once

// Private to results/ (not installed): how the result files and the reports write a number, in
// one place, so that report.md, summary.csv, report.json, compare's summary and trials.jsonl
// agree.
//
// NaN, for people, is "-": in these tables it stands for a value that does not exist (the side
// of a comparison that lacks the trial, a spread of infinite values), and "-" is what the
// tables print for "none" elsewhere. For machines (CSV) it stays "nan", which every CSV reader
// takes as NaN.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "trajbench/results/statistics.h"

namespace trajbench::detail {

// For people (Markdown, the terminal): 7 significant digits; "inf", "-inf"; NaN as "-".
std::string Number(double value);
// 4 significant digits, for dense tables; the same words for non-finite values.
std::string ShortNumber(double value);
// For machines (CSV): the shortest text that reads back to the same double; "inf", "-inf", "nan".
std::string CsvNumber(double value);
// A p-value: 4 decimals, or 2 significant digits in exponent form below 1e-4.
std::string Probability(double p);
// A CSV field per RFC 4180: quoted, with quotes doubled, when it holds a comma, a quote or a
// line break. Specs refuse such labels, but folders written before that may hold them.
std::string CsvField(const std::string& text);

// JSON has no infinity or NaN: a non-finite number is written as null ...
nlohmann::json JsonNumber(double value);
// A sample's descriptive statistics by the names the result files give them, in their order
// after n (a count): mean, stddev, min, q1, median, q3, max (summary.csv's rows, report.json's
// fields).
inline constexpr std::pair<const char*, double Descriptive::*> kDescriptiveFields[] = {
    {"mean", &Descriptive::mean}, {"stddev", &Descriptive::stddev}, {"min", &Descriptive::min},
    {"q1", &Descriptive::q1},     {"median", &Descriptive::median}, {"q3", &Descriptive::q3},
    {"max", &Descriptive::max}};
// ... as report.json and compare --json write them: n, then the fields above, non-finite ones
// null.
nlohmann::json ToJson(const Descriptive& d);

// ... and null is read back as +inf (a cost never evaluated, the only non-finite value a result
// file holds).
double NumberFromJson(const nlohmann::json& json);

}  // namespace trajbench::detail

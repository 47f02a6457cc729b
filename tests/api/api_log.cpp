// Recording and comparing the logs of the differential API tests (see api_log.hpp).
// A mismatch is described with the entry's label and both sides' values, so a failing
// test names the exact call and what each implementation answered.
#include "api_log.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

namespace mgl::apitest {

Entry& Log::add(const std::string& label, Kind kind, std::vector<double> values) {
  Entry e;
  e.label = label;
  e.kind = kind;
  e.values = std::move(values);
  entries_.push_back(std::move(e));
  return entries_.back();
}

Entry& Log::integers(const std::string& label, const int* v, int n) {
  return add(label, Kind::integer, std::vector<double>(v, v + n));
}

Entry& Log::booleans(const std::string& label, const unsigned char* v, int n) {
  return add(label, Kind::boolean, std::vector<double>(v, v + n));
}

Entry& Log::floats(const std::string& label, const float* v, int n) {
  return add(label, Kind::real, std::vector<double>(v, v + n));
}

Entry& Log::doubles(const std::string& label, const double* v, int n) {
  return add(label, Kind::real, std::vector<double>(v, v + n));
}

Entry& Log::text(const std::string& label, const char* s) {
  Entry& e = add(label, Kind::text, {s ? 1.0 : 0.0});
  e.text = s ? s : "(null)";
  return e;
}

Entry& Log::bytes(const std::string& label, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  return add(label, Kind::integer, std::vector<double>(p, p + n));
}

CompareResult& CompareResult::operator+=(const CompareResult& o) {
  errors_compared += o.errors_compared;
  values_compared += o.values_compared;
  spec_checked += o.spec_checked;
  mesa_deviations += o.mesa_deviations;
  informative_differences += o.informative_differences;
  known_gaps += o.known_gaps;
  failures.insert(failures.end(), o.failures.begin(), o.failures.end());
  notes.insert(notes.end(), o.notes.begin(), o.notes.end());
  return *this;
}

namespace {

const char* error_name(double code) {
  switch (static_cast<unsigned>(code)) {
    case 0: return "GL_NO_ERROR";
    case 0x0500: return "GL_INVALID_ENUM";
    case 0x0501: return "GL_INVALID_VALUE";
    case 0x0502: return "GL_INVALID_OPERATION";
    case 0x0503: return "GL_STACK_OVERFLOW";
    case 0x0504: return "GL_STACK_UNDERFLOW";
    case 0x0505: return "GL_OUT_OF_MEMORY";
    default: return nullptr;
  }
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool values_equal(const Entry& a, const Entry& b) {
  if (a.kind == Kind::text && a.text != b.text) return false;
  if (a.values.size() != b.values.size()) return false;
  for (std::size_t i = 0; i < a.values.size(); ++i)
    if (!same(a.values[i], b.values[i])) return false;
  return true;
}

// Elements are compared relative to the largest magnitude of either matrix: a product
// that cancels to about zero carries the rounding error of its largest terms.
bool matrices_close(const Entry& a, const Entry& b, std::string& detail) {
  if (a.values.size() != b.values.size()) return false;
  double scale = 0.0;
  for (std::size_t i = 0; i < a.values.size(); ++i)
    scale = std::max({scale, std::fabs(a.values[i]), std::fabs(b.values[i])});
  const double tol = a.ulps * static_cast<double>(FLT_EPSILON) * std::max(scale, static_cast<double>(FLT_MIN));
  bool ok = true;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const double d = std::fabs(a.values[i] - b.values[i]);
    if (same(a.values[i], b.values[i])) continue;
    if (!(d <= tol)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " [element %zu: %.9g vs %.9g, |diff| %.3g > tolerance %.3g]", i, a.values[i],
                    b.values[i], d, tol);
      detail += buf;
      ok = false;
    }
  }
  return ok;
}

bool values_within(const Entry& a, const Entry& b, std::string& detail) {
  if (a.values.size() != b.values.size()) return false;
  bool ok = true;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (same(a.values[i], b.values[i]) || std::fabs(a.values[i] - b.values[i]) <= a.tolerance) continue;
    if (ok) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " [first at value %zu: %.9g vs %.9g, tolerance %.3g]", i, a.values[i],
                    b.values[i], a.tolerance);
      detail += buf;
    }
    ok = false;
  }
  return ok;
}

std::string byte_difference(const Entry& a, const Entry& b) {
  std::size_t differing = 0, first = 0;
  const std::size_t n = std::min(a.values.size(), b.values.size());
  for (std::size_t i = 0; i < n; ++i)
    if (!same(a.values[i], b.values[i]) && differing++ == 0) first = i;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%zu of %zu values differ (sizes %zu / %zu), first at index %zu: %.9g vs %.9g",
                differing, n, a.values.size(), b.values.size(), first, first < n ? a.values[first] : 0.0,
                first < n ? b.values[first] : 0.0);
  return buf;
}

}  // namespace

std::string format_values(Kind kind, const std::vector<double>& values, const std::string& text) {
  if (kind == Kind::text) return !values.empty() && values[0] != 0.0 ? "\"" + text + "\"" : "(null)";
  std::string out = "{";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ", ";
    const double v = values[i];
    char buf[64];
    if (kind == Kind::error && error_name(v)) {
      out += error_name(v);
      continue;
    }
    if (kind == Kind::real)
      std::snprintf(buf, sizeof buf, "%.9g", v);
    else if (kind == Kind::flag || kind == Kind::boolean)
      std::snprintf(buf, sizeof buf, "%s", v != 0.0 ? "true" : "false");
    else if (std::fabs(v) >= 256 && v == std::floor(v) && std::fabs(v) < 4294967296.0)
      std::snprintf(buf, sizeof buf, "%.0f (0x%llX)", v,
                    static_cast<unsigned long long>(static_cast<long long>(v)) & 0xFFFFFFFFull);
    else
      std::snprintf(buf, sizeof buf, "%.9g", v);
    out += buf;
  }
  return out + "}";
}

namespace {

bool equal_as_float(const Entry& a, const Entry& b) {
  if (a.values.size() != b.values.size()) return false;
  for (std::size_t i = 0; i < a.values.size(); ++i)
    if (!same(static_cast<float>(a.values[i]), static_cast<float>(b.values[i]))) return false;
  return true;
}

bool equals_expected(const Entry& e) {
  if (e.values.size() != e.expected.size()) return false;
  for (std::size_t i = 0; i < e.values.size(); ++i)
    if (!same(e.values[i], e.expected[i])) return false;
  return true;
}

std::string shown(const Entry& e) {
  if (e.values.size() <= 32) return format_values(e.kind, e.values, e.text);
  std::string s = "[";
  s.append(std::to_string(e.values.size())).append(" values]");
  return s;
}

}  // namespace

CompareResult compare_logs(const Log& minigl, const Log& mesa) {
  CompareResult r;
  const auto& a = minigl.entries();
  const auto& b = mesa.entries();
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Entry& x = a[i];
    const Entry& y = b[i];
    if (x.label != y.label || x.kind != y.kind || x.rule != y.rule) {
      r.failures.push_back("logs diverge at entry " + std::to_string(i) + ": miniGL '" + x.label + "', Mesa '" +
                           y.label + "'");
      return r;
    }
    const std::size_t count = x.kind == Kind::text ? 1 : x.values.size();
    std::string detail;
    if (x.values.size() > 32) detail = " (" + byte_difference(x, y) + ")";
    const std::string both = ": miniGL " + shown(x) + ", Mesa " + shown(y);

    if (x.rule == Rule::spec) {
      r.spec_checked += count;
      const std::string want = format_values(x.kind, x.expected);
      if (!equals_expected(x))
        r.failures.push_back(x.label + ": miniGL " + shown(x) + ", the specification says " + want +
                             " (Mesa " + shown(y) + ")");
      if (!equals_expected(y)) {
        ++r.mesa_deviations;
        r.notes.push_back("Mesa departs from GL 1.5: " + x.label + ": Mesa " + shown(y) + ", specification " + want);
      }
      continue;
    }

    bool equal = false;
    switch (x.rule) {
      case Rule::matrix_ulps: equal = matrices_close(x, y, detail); break;
      case Rule::absolute: equal = values_within(x, y, detail); break;
      case Rule::as_float: equal = x.kind == Kind::text ? values_equal(x, y) : equal_as_float(x, y); break;
      default: equal = values_equal(x, y); break;
    }
    if (x.rule == Rule::informative) {
      if (!equal) {
        ++r.informative_differences;
        r.notes.push_back("implementation-defined, differs: " + x.label + both + detail);
      }
      continue;
    }
    if (x.rule == Rule::known_gap) {
      if (!equal) {
        ++r.known_gaps;
        r.notes.push_back("known miniGL gap: " + x.label + both + detail);
      } else {
        r.notes.push_back("known gap now agrees (drop the marking): " + x.label + both);
      }
      continue;
    }
    if (x.kind == Kind::error)
      r.errors_compared += count;
    else
      r.values_compared += count;
    if (!equal) r.failures.push_back(x.label + both + detail);
  }
  if (a.size() != b.size())
    r.failures.push_back("logs have different lengths: miniGL " + std::to_string(a.size()) + ", Mesa " +
                         std::to_string(b.size()));
  return r;
}

}  // namespace mgl::apitest

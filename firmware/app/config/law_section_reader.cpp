#include "app/config/law_section_reader.hpp"

#include <cmath>
#include <exception>
#include <vector>

namespace divepilot::app::config {

template <class F>
void LawSectionReader::guarded(F&& read) noexcept {
  if (error_) return;  // the first failure is the one reported
  try {
    read();
  } catch (const ConfigError& e) {
    error_ = e.what();
  } catch (const std::exception& e) {
    error_ = top_.file() + ": " + e.what();
  }
}

void LawSectionReader::number(std::string_view key, double& value, double lo, double hi,
                              std::string_view accepted) noexcept {
  guarded([&] { value = top_.number_or(full_key(key), value, lo, hi, accepted); });
}

void LawSectionReader::number_or_word(std::string_view key, double& value, bool& is_word, std::string_view word,
                                      double lo, double hi, std::string_view accepted) noexcept {
  guarded([&] {
    const std::string k = full_key(key);
    const toml::node* n = top_.has(k) ? top_.node(k) : nullptr;
    if (n != nullptr && n->is_string()) {
      if (n->value<std::string>().value_or("") != word) {
        top_.fail(k, "not a number or \"" + std::string(word) + "\"", accepted);
      }
      is_word = true;
      top_.record(k, std::string(word));
      return;
    }
    value = top_.number_or(k, value, lo, hi, accepted);
    if (n != nullptr) is_word = false;
  });
}

void LawSectionReader::integer(std::string_view key, int& value, int lo, int hi, std::string_view accepted) noexcept {
  guarded([&] { value = static_cast<int>(top_.integer_or(full_key(key), value, lo, hi, accepted)); });
}

void LawSectionReader::numbers(std::string_view key, double* values, int n, double lo, double hi,
                               std::string_view accepted) noexcept {
  guarded([&] { read_numbers(top_, full_key(key), values, n, lo, hi, accepted); });
}

void LawSectionReader::poles(std::string_view key, std::complex<double>* poles, int n) noexcept {
  guarded([&] { read_poles(top_, full_key(key), poles, n); });
}

void LawSectionReader::fail(std::string_view key, std::string_view reason, std::string_view accepted) noexcept {
  guarded([&] { top_.fail(full_key(key), reason, accepted); });
}

void LawSectionReader::rethrow() const {
  if (error_) throw ConfigError(*error_);
}

void read_numbers(TomlReader& r, std::string_view key, double* values, int n, double lo, double hi,
                  std::string_view accepted) {
  const auto size = static_cast<std::size_t>(n);
  if (r.has(key)) {
    const std::vector<double> v = r.numbers(key, size, size, lo, hi, accepted);
    for (std::size_t i = 0; i < size; ++i) values[i] = v[i];
    return;
  }
  (void)r.optional_numbers(key, size, size, lo, hi, accepted);  // a known key, absent
  toml::array a;
  for (std::size_t i = 0; i < size; ++i) a.push_back(values[i]);
  r.record(key, std::move(a));
}

void read_poles(TomlReader& r, std::string_view key, std::complex<double>* poles, int n, PoleHalfPlane half_plane) {
  const auto size = static_cast<std::size_t>(n);
  const bool open = half_plane == PoleHalfPlane::open_left;
  if (const toml::node* node = r.node(key); node != nullptr) {
    const std::string accepted = "an array of " + std::to_string(n) + " poles in 1/s, each a number or [re, im], " +
                                 (open ? "every real part < 0" : "every real part <= 0");
    const toml::array* arr = node->as_array();
    if (arr == nullptr || arr->size() != size) r.fail(key, "not an array of " + std::to_string(n), accepted);
    std::vector<std::complex<double>> p(size);
    for (std::size_t i = 0; i < size; ++i) {
      const toml::node& e = *arr->get(i);
      if (const auto x = e.value<double>(); x && e.is_number()) {
        p[i] = *x;
      } else if (const toml::array* pair = e.as_array(); pair != nullptr && pair->size() == 2 &&
                                                        pair->get(0)->is_number() && pair->get(1)->is_number()) {
        p[i] = {*pair->get(0)->value<double>(), *pair->get(1)->value<double>()};
      } else {
        r.fail(key, "element " + std::to_string(i) + " is neither a number nor [re, im]", accepted);
      }
      if (!std::isfinite(p[i].real()) || !std::isfinite(p[i].imag())) {
        r.fail(key, "element " + std::to_string(i) + " is not finite", accepted);
      }
      if (p[i].real() > 0.0 || (open && p[i].real() == 0.0)) {
        r.fail(key, "element " + std::to_string(i) + (p[i].real() > 0.0 ? " is unstable (real part > 0)" : " does not decay (real part 0)"),
               accepted);
      }
    }
    for (std::size_t i = 0; i < size; ++i) poles[i] = p[i];
  }
  toml::array a;
  for (std::size_t i = 0; i < size; ++i) {
    if (poles[i].imag() == 0.0) {
      a.push_back(poles[i].real());
    } else {
      a.push_back(toml::array{poles[i].real(), poles[i].imag()});
    }
  }
  r.record(key, std::move(a));
}

}  // namespace divepilot::app::config

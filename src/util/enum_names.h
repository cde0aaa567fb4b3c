#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

// One table of names per enum, used both to read it from a file and to print
// it, so that the two can never disagree.
namespace spp::util {

template <class E>
struct Named {
  std::string_view name;
  E value;
};

template <class E, std::size_t N>
using NameTable = std::array<Named<E>, N>;

template <class E, std::size_t N>
constexpr std::string_view nameOf(const NameTable<E, N>& table, E value) {
  for (const Named<E>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

template <class E, std::size_t N>
constexpr std::optional<E> valueOf(const NameTable<E, N>& table, std::string_view name) {
  for (const Named<E>& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

// "\"a\", \"b\" or \"c\"": for messages that list what is accepted.
template <class E, std::size_t N>
std::string quotedNames(const NameTable<E, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += "\"" + std::string(table[i].name) + "\"";
  }
  return out;
}

}  // namespace spp::util

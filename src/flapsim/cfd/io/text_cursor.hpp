#pragma once
/// @file
/// Internal helpers of the mesh file readers and writers: reading a whole file, a cursor over
/// text that keeps the line number for messages, locale-independent number parsing and
/// shortest round-trip number formatting. Not part of the public interface.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <system_error>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io::detail {

/// The whole file as bytes. Throws IoError if it cannot be opened or read.
inline std::string read_file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file.string() + ": cannot open file for reading");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw IoError(file.string() + ": cannot determine the file size");
  data.resize(static_cast<std::size_t>(size));
  in.seekg(0, std::ios::beg);
  if (!in.read(data.data(), size)) throw IoError(file.string() + ": read failed");
  return data;
}

/// Parses a whole token as a double (accepts a leading '+', Fortran's 1.0D+00 exponent).
inline bool parse_double(std::string_view tok, double& value) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  if (ec == std::errc() && ptr == tok.data() + tok.size()) return true;
  if (tok.find_first_of("dD") != std::string_view::npos && tok.size() < 64) {
    std::string copy(tok);
    for (char& ch : copy)
      if (ch == 'd' || ch == 'D') ch = 'e';
    auto [p2, e2] = std::from_chars(copy.data(), copy.data() + copy.size(), value);
    return e2 == std::errc() && p2 == copy.data() + copy.size();
  }
  return false;
}

/// Parses a whole token as an integer in the given base.
inline bool parse_int(std::string_view tok, long long& value, int base = 10) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value, base);
  return ec == std::errc() && ptr == tok.data() + tok.size();
}

/// Parses a whole token as a value of T: integers also accept a whole-valued real ("3.0",
/// as some writers print connectivity), reals any number parse_double takes.
template <class T>
bool parse_value(std::string_view tok, T& out) {
  double d = 0;
  if constexpr (std::is_integral_v<T>) {
    long long v = 0;
    if (parse_int(tok, v)) {
      out = static_cast<T>(v);
      return true;
    }
    if (parse_double(tok, d) && d == std::floor(d) && std::fabs(d) < 9e15) {
      out = static_cast<T>(d);
      return true;
    }
    return false;
  } else {
    if (!parse_double(tok, d)) return false;
    out = static_cast<T>(d);
    return true;
  }
}

/// The real number whose IEEE bits (4 or 8 bytes, already in host order) are `bits`.
inline double real_from_bits(std::uint64_t bits, int size) {
  if (size == 4) {
    const auto b32 = static_cast<std::uint32_t>(bits);
    float f;
    std::memcpy(&f, &b32, 4);
    return f;
  }
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}

/// The integer whose `size` low bytes are `bits`: sign-extended when signed and narrower than
/// 64 bits. An unsigned 64-bit value above the long long range comes back negative.
inline long long integer_from_bits(std::uint64_t bits, int size, bool is_signed) {
  if (is_signed && size < 8 && ((bits >> (8 * size - 1)) & 1))
    return static_cast<long long>(bits | (~0ULL << (8 * size)));
  return static_cast<long long>(bits);
}

/// Appends the shortest decimal form that reads back to the same double.
inline void append_number(std::string& out, double v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? ptr : buf);
}
inline void append_number(std::string& out, long long v) {
  char buf[24];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? ptr : buf);
}

/// Writes `text` to `file`, throwing IoError if it cannot be opened or written.
inline void write_file_bytes(const std::filesystem::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(file.string() + ": cannot open file for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.flush();
  if (!out) throw IoError(file.string() + ": write failed");
}

/// Cursor over text: whitespace-separated tokens (optionally also split at parentheses, for
/// Fluent), with the current line number kept for messages "file:line: ...".
class TextCursor {
 public:
  TextCursor(std::string_view text, const std::filesystem::path& file, std::size_t pos = 0)
      : text_(text), file_(file.string()), pos_(pos) {}

  /// Skips spaces, tabs, carriage returns and newlines (counting lines).
  void skip_space() {
    while (pos_ < text_.size()) {
      const char ch = text_[pos_];
      if (ch == '\n') {
        ++line_;
      } else if (ch != ' ' && ch != '\t' && ch != '\r' && ch != '\f' && ch != '\v') {
        break;
      }
      ++pos_;
    }
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  /// Next character after white space, '\0' at the end.
  char peek_char() {
    skip_space();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  /// Consumes `ch` after white space or fails with "expected 'ch' <context>".
  void expect_char(char ch, std::string_view context) {
    if (peek_char() != ch) {
      if (pos_ >= text_.size())
        fail("unexpected end of file, expected '" + std::string(1, ch) + "' " +
             std::string(context));
      fail("expected '" + std::string(1, ch) + "' " + std::string(context) + ", found '" +
           std::string(1, text_[pos_]) + "'");
    }
    ++pos_;
  }
  /// Next token (empty at the end of the text). With split_parens, '(' and ')' end a token.
  std::string_view token(bool split_parens = false) {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const char ch = text_[pos_];
      if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v') break;
      if (split_parens && (ch == '(' || ch == ')')) break;
      ++pos_;
    }
    return text_.substr(start, pos_ - start);
  }
  /// Next token, failing at the end of the text with "unexpected end of file, expected <what>".
  std::string_view required_token(std::string_view what, bool split_parens = false) {
    std::string_view tok = token(split_parens);
    if (tok.empty()) {
      if (pos_ < text_.size())
        fail("expected " + std::string(what) + ", found '" + std::string(1, text_[pos_]) + "'");
      fail("unexpected end of file, expected " + std::string(what));
    }
    return tok;
  }
  long long integer(std::string_view what, int base = 10, bool split_parens = false) {
    std::string_view tok = required_token(what, split_parens);
    long long v = 0;
    if (!parse_int(tok, v, base))
      fail("expected " + std::string(what) + ", found '" + shorten(tok) + "'");
    return v;
  }
  double real(std::string_view what, bool split_parens = false) {
    std::string_view tok = required_token(what, split_parens);
    double v = 0;
    if (!parse_double(tok, v))
      fail("expected " + std::string(what) + ", found '" + shorten(tok) + "'");
    return v;
  }
  /// The rest of the current line (without the newline), moving to the next line.
  std::string_view rest_of_line() {
    const std::size_t start = pos_;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    pos_ = end < text_.size() ? end + 1 : end;
    if (end < text_.size()) ++line_;
    std::string_view line = text_.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }

  /// A saved position, to look ahead and come back.
  struct Mark {
    std::size_t pos;
    long line;
  };
  Mark mark() const { return {pos_, line_}; }
  void reset(Mark m) {
    pos_ = m.pos;
    line_ = m.line;
  }

  std::size_t pos() const { return pos_; }
  /// Moves forward to byte `pos`, counting the lines passed.
  void advance_to(std::size_t pos) {
    for (; pos_ < pos && pos_ < text_.size(); ++pos_)
      if (text_[pos_] == '\n') ++line_;
  }
  /// Moves to byte `pos` (binary blocks); the line counter stops being meaningful after this.
  void set_pos(std::size_t pos) { pos_ = pos; }
  std::size_t remaining() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }
  long line() const { return line_; }
  std::string_view text() const { return text_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& message) const {
    throw IoError(file_ + ":" + std::to_string(line_) + ": " + message);
  }
  /// For binary content: "file: byte offset N: message".
  [[noreturn]] void fail_at_byte(std::size_t offset, const std::string& message) const {
    throw IoError(file_ + ": byte offset " + std::to_string(offset) + ": " + message);
  }

  /// A token cut to a length fit for a message.
  static std::string shorten(std::string_view tok) {
    return tok.size() <= 40 ? std::string(tok) : std::string(tok.substr(0, 40)) + "...";
  }

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  long line_ = 1;
};

}  // namespace flapsim::cfd::io::detail

#include "candela/scene/importers/pbrt/tokenizer.h"

#include <fstream>
#include <sstream>

#include "candela/core/error.h"
#include "candela/scene/scene_limits.h"

namespace candela::pbrt {

Tokenizer::Tokenizer(std::string path, const std::string& from) : path_(std::move(path)) {
  // Before reading: /dev/zero or a FIFO would never end.
  limits::check_input_file(path_, "pbrt file", limits::kMaxPbrtFileBytes);
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw InputError(from + "cannot open '" + path_ + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  text_ = ss.str();
}

std::optional<Token> Tokenizer::next() {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (is_space(c)) {
      if (c == '\n') ++line_;
      ++pos_;
    } else if (c == '#') {  // a comment runs to the end of the line
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
  if (pos_ >= text_.size()) return std::nullopt;
  Token token;
  token.line = line_;
  const char c = text_[pos_];
  if (c == '[' || c == ']') {
    token.text = std::string(1, c);
    ++pos_;
    return token;
  }
  if (c == '"') {
    token.quoted = true;
    ++pos_;
    while (true) {
      if (pos_ >= text_.size() || text_[pos_] == '\n')
        throw InputError(path_ + ":" + std::to_string(token.line) +
                         ": unterminated string: expected a closing '\"' on the same line");
      const char s = text_[pos_++];
      if (s == '"') break;
      if (s != '\\') {
        token.text += s;
        continue;
      }
      if (pos_ >= text_.size()) continue;
      const char e = text_[pos_++];
      switch (e) {
        case 'b':
          token.text += '\b';
          break;
        case 'f':
          token.text += '\f';
          break;
        case 'n':
          token.text += '\n';
          break;
        case 'r':
          token.text += '\r';
          break;
        case 't':
          token.text += '\t';
          break;
        default:
          token.text += e;
          break;  // \\ \' \"
      }
    }
    return token;
  }
  while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '"' &&
         text_[pos_] != '[' && text_[pos_] != ']' && text_[pos_] != '#')
    token.text += text_[pos_++];
  return token;
}

std::optional<Token> TokenStream::next() {
  if (pending_) {
    std::optional<Token> t = std::move(pending_);
    pending_.reset();
    return t;
  }
  while (!files_.empty()) {
    current_path_ = files_.back()->path();
    if (std::optional<Token> t = files_.back()->next()) {
      last_line_ = t->line;
      return t;
    }
    last_line_ = files_.back()->line();
    if (files_.size() == 1) return std::nullopt;  // keep the main file's name for messages
    files_.pop_back();
  }
  return std::nullopt;
}

}  // namespace candela::pbrt

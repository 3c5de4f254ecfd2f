// The tokens of a pbrt-v4 scene file (pbrt-v4 src/pbrt/parser.cpp, Tokenizer::Next): quoted
// strings (with the escapes \b \f \n \r \t \\ \' \"), '[' and ']', '#' comments to the end of the
// line, and bare words (directive names, numbers, true/false) ended by white space, a quote or a
// bracket. Every token keeps its file and line for messages ("file:line: ...").
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace candela::pbrt {

struct Token {
  std::string text;     // a quoted string without its quotes, else the word as written
  bool quoted = false;  // a "..." string
  int line = 0;
};

class Tokenizer {
 public:
  // Reads the whole file; InputError "path: cannot open ..." otherwise. `from` names the
  // directive that included it, for the message ("scene.pbrt:3: Include: ...").
  Tokenizer(std::string path, const std::string& from);

  // The next token, or nullopt at the end of the file; comments are skipped.
  // InputError "file:line: unterminated string" for a string without its closing quote.
  std::optional<Token> next();
  const std::string& path() const { return path_; }
  int line() const { return line_; }

 private:
  std::string path_;
  std::string text_;
  size_t pos_ = 0;
  int line_ = 1;
};

// The stack of open files (Include pushes one) with one token of look-ahead.
class TokenStream {
 public:
  void push(std::unique_ptr<Tokenizer> file) { files_.push_back(std::move(file)); }
  // The next token of the innermost open file, going back to the including file at its end.
  std::optional<Token> next();
  void unget(Token token) { pending_ = std::move(token); }
  // The file the last token came from, and "file:line" of a token.
  const std::string& path() const { return current_path_; }
  std::string where(const Token& token) const {
    return current_path_ + ":" + std::to_string(token.line);
  }
  std::string where_end() const { return current_path_ + ":" + std::to_string(last_line_); }

 private:
  std::vector<std::unique_ptr<Tokenizer>> files_;
  std::optional<Token> pending_;
  std::string current_path_;
  int last_line_ = 0;
};

}  // namespace candela::pbrt

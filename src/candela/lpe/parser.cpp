// Recursive-descent parser of light path expressions (grammar in docs/LPE.md):
//
//   alternation := concat ('|' concat)*
//   concat      := repeat repeat*
//   repeat      := atom ('*' | '+' | '?')*
//   atom        := 'L' | 'E' | 'D' | 'G' | 'S' | 'V' | '.' | '[' '^'? letter+ ']' | '(' alternation
//   ')'
//
// Whitespace is ignored everywhere. Every error names the 1-based column of the character at
// fault, or the column just past the end.
#include <fmt/format.h>

#include <cctype>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "candela/lpe/lpe.h"

namespace candela::lpe {

namespace {

constexpr std::string_view kAtomStart = "L E D G S V . ( [";
constexpr int kMaxNesting =
    200;  // parentheses; keeps the recursion (here and in the compiler) shallow

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_utf8_continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0u) == 0x80u;
}

// The expression on one line: line breaks and tabs become spaces so the caret lines up.
std::string one_line(std::string_view source) {
  std::string s(source);
  for (char& c : s)
    if (is_space(c)) c = ' ';
  return s;
}

}  // namespace

LpeError::LpeError(std::string_view source, int column_in, const std::string& reason_in)
    : InputError(
          fmt::format("light path expression '{}': column {}: {}\n  {}\n  {}^", one_line(source),
                      column_in, reason_in, one_line(source),
                      std::string(static_cast<size_t>(column_in > 0 ? column_in - 1 : 0), ' '))),
      column(column_in),
      reason(reason_in) {}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  Expression parse() {
    skip_space();
    if (at_end()) fail(pos_, fmt::format("empty expression: expected one of {}", kAtomStart));
    const int root = parse_alternation();
    skip_space();
    if (!at_end()) fail(pos_, "unbalanced ')': no '(' before it");  // concat stops only at ')'

    Expression e;
    e.source_ = std::string(text_);
    e.uses_glossy_ = uses_glossy_;
    e.root_ = compact(root, &e.nodes_);
    check_classes(e);
    return e;
  }

 private:
  // --- grammar -------------------------------------------------------------------------------

  int parse_alternation() {
    std::vector<int> alternatives;
    append_flattened(parse_concat(), Node::Kind::kAlternation, &alternatives);
    for (skip_space(); peek() == '|'; skip_space()) {
      ++pos_;
      append_flattened(parse_concat(), Node::Kind::kAlternation, &alternatives);
    }
    return join(Node::Kind::kAlternation, std::move(alternatives));
  }

  int parse_concat() {
    std::vector<int> items;
    append_flattened(parse_repeat(), Node::Kind::kConcat, &items);
    for (skip_space(); !at_end() && peek() != '|' && peek() != ')'; skip_space())
      append_flattened(parse_repeat(), Node::Kind::kConcat, &items);
    return join(Node::Kind::kConcat, std::move(items));
  }

  int parse_repeat() {
    int node = parse_atom();
    for (skip_space(); !at_end(); skip_space()) {
      Node::Kind kind;
      switch (peek()) {
        case '*':
          kind = Node::Kind::kStar;
          break;
        case '+':
          kind = Node::Kind::kPlus;
          break;
        case '?':
          kind = Node::Kind::kOptional;
          break;
        default:
          return node;
      }
      ++pos_;
      node = repeat(node, kind);
    }
    return node;
  }

  int parse_atom() {
    skip_space();
    if (at_end()) fail(pos_, fmt::format("expected one of {} but found the end", kAtomStart));
    const size_t start = pos_;
    const char c = peek();
    switch (c) {
      case '(':
        return parse_group();
      case '[':
        return parse_class();
      case '.':
        ++pos_;
        return atom(kAllEvents, start);
      case ')':
        if (depth_ == 0) fail(pos_, "unbalanced ')': no '(' before it");
        fail(pos_, fmt::format("expected one of {} but found ')'", kAtomStart));
      case '|':
        fail(pos_,
             fmt::format("expected one of {} before '|' (an alternative is empty)", kAtomStart));
      case '*':
      case '+':
      case '?':
        fail(pos_, fmt::format("'{}' has nothing to repeat: expected one of {} before it", c,
                               kAtomStart));
      default:
        break;
    }
    Event e;
    if (!event_from_letter(c, &e)) fail(pos_, unexpected(kAtomStart, pos_));
    ++pos_;
    if (e == Event::kGlossy) uses_glossy_ = true;
    return atom(event_bit(e), start);
  }

  int parse_group() {
    const size_t open = pos_++;
    skip_space();
    if (peek() == ')')
      fail(pos_, fmt::format("empty group: expected one of {} before ')'", kAtomStart));
    if (++depth_ > kMaxNesting)
      fail(open, fmt::format("parentheses nested deeper than {}", kMaxNesting));
    const int inner = parse_alternation();
    --depth_;
    skip_space();
    if (at_end())
      fail(pos_, fmt::format("missing ')' to close the '(' at column {}", column(open)));
    ++pos_;  // ')': parse_concat stops only at the end, '|' (taken above) or ')'
    return inner;
  }

  int parse_class() {
    const size_t open = pos_++;
    skip_space();
    const bool negated = peek() == '^';
    if (negated) ++pos_;
    EventMask listed = 0;
    for (skip_space();; skip_space()) {
      if (at_end())
        fail(pos_, fmt::format("missing ']' to close the '[' at column {}", column(open)));
      if (peek() == ']') break;
      Event e;
      if (!event_from_letter(peek(), &e)) fail(pos_, unexpected("L E D G S V ]", pos_));
      if (e == Event::kGlossy) uses_glossy_ = true;
      listed |= event_bit(e);
      ++pos_;
    }
    if (listed == 0) fail(pos_, "empty class: expected one of L E D G S V before ']'");
    ++pos_;
    const EventMask events = negated ? static_cast<EventMask>(kAllEvents & ~listed) : listed;
    if (events == 0) fail(open, "class matches no event");
    return atom(events, open);
  }

  // --- tree building -------------------------------------------------------------------------

  int atom(EventMask events, size_t pos) {
    Node n;
    n.kind = Node::Kind::kEvents;
    n.events = events;
    n.column = column(pos);
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }

  // A repeat of a repeat is one repeat: X** = X*, X++ = X+, X?? = X?, and any mix is X*.
  int repeat(int child, Node::Kind kind) {
    Node& c = nodes_[static_cast<size_t>(child)];
    if (c.kind == Node::Kind::kStar || c.kind == Node::Kind::kPlus ||
        c.kind == Node::Kind::kOptional) {
      if (c.kind != kind) c.kind = Node::Kind::kStar;
      return child;
    }
    Node n;
    n.kind = kind;
    n.column = c.column;
    n.children = {child};
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }

  // Concatenation and alternation are associative: a group of the same kind is spliced in.
  void append_flattened(int node, Node::Kind kind, std::vector<int>* list) const {
    const Node& n = nodes_[static_cast<size_t>(node)];
    if (n.kind == kind)
      list->insert(list->end(), n.children.begin(), n.children.end());
    else
      list->push_back(node);
  }

  int join(Node::Kind kind, std::vector<int> children) {
    if (children.size() == 1) return children[0];
    Node n;
    n.kind = kind;
    n.column = nodes_[static_cast<size_t>(children[0])].column;
    n.children = std::move(children);
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }

  // Copies the nodes reachable from `node` in pre-order (the root becomes node 0), dropping
  // those spliced away by flattening.
  int compact(int node, std::vector<Node>* out) const {
    const int index = static_cast<int>(out->size());
    out->push_back(nodes_[static_cast<size_t>(node)]);
    std::vector<int> children;
    for (int child : nodes_[static_cast<size_t>(node)].children)
      children.push_back(compact(child, out));
    (*out)[static_cast<size_t>(index)].children = std::move(children);
    return index;
  }

  // Once the whole expression is read: without G, a class that matches only G matches nothing.
  void check_classes(const Expression& e) const {
    for (const Node& n : e.nodes())
      if (n.kind == Node::Kind::kEvents && e.effective_events(n) == 0)
        throw LpeError(text_, n.column,
                       "class matches no event (the expression names no G, so a glossy event "
                       "counts as S)");
  }

  // --- characters ----------------------------------------------------------------------------

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void skip_space() {
    while (!at_end() && is_space(text_[pos_])) ++pos_;
  }

  // 1-based column of byte offset pos, counting UTF-8 characters.
  int column(size_t pos) const {
    int col = 1;
    for (size_t i = 0; i < pos && i < text_.size(); ++i)
      if (!is_utf8_continuation(text_[i])) ++col;
    return col;
  }

  // "expected one of <expected> but found 'x'", with a hint for lowercase event letters.
  std::string unexpected(std::string_view expected, size_t pos) const {
    const char c = text_[pos];
    std::string found;
    if (static_cast<unsigned char>(c) >= 0x80u) {
      size_t end = pos + 1;
      while (end < text_.size() && is_utf8_continuation(text_[end])) ++end;
      found = fmt::format("'{}'", text_.substr(pos, end - pos));
    } else if (std::isprint(static_cast<unsigned char>(c))) {
      found = fmt::format("'{}'", c);
    } else {
      found = fmt::format("the character 0x{:02x}", static_cast<unsigned>(c));
    }
    std::string message = fmt::format("expected one of {} but found {}", expected, found);
    Event e;
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (upper != c && event_from_letter(upper, &e))
      message += fmt::format(" (event letters are uppercase: did you mean '{}'?)", upper);
    return message;
  }

  [[noreturn]] void fail(size_t pos, const std::string& reason) const {
    throw LpeError(text_, column(pos), reason);
  }

  std::string_view text_;
  size_t pos_ = 0;
  int depth_ = 0;
  bool uses_glossy_ = false;
  std::vector<Node> nodes_;
};

Expression Expression::parse(std::string_view text) {
  return Parser(text).parse();
}

}  // namespace candela::lpe

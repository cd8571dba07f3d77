// Developer-tier invariants. A failed CHECK is a bug in shadelab: it prints the expression,
// both values and the source location, then aborts. SHADELAB_DCHECK compiles out in release
// builds (NDEBUG) and is for hot loops.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace shadelab::detail {
[[noreturn]] inline void checkFailed(const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "shadelab: internal error (a bug, please report it) at %s:%d: %s\n", file, line,
               message.c_str());
  std::abort();
}
template <typename A, typename B>
std::string describeBinary(const char* expr, const A& a, const B& b) {
  std::ostringstream s;
  s << "CHECK(" << expr << ") failed with " << a << " vs " << b;
  return s.str();
}
}  // namespace shadelab::detail

#define SHADELAB_CHECK(cond)                                                                     \
  do {                                                                                           \
    if (!(cond)) ::shadelab::detail::checkFailed(__FILE__, __LINE__, "CHECK(" #cond ") failed"); \
  } while (0)

#define SHADELAB_CHECK_OP(a, op, b)                                                         \
  do {                                                                                      \
    const auto& shadelab_va = (a);                                                          \
    const auto& shadelab_vb = (b);                                                          \
    if (!(shadelab_va op shadelab_vb))                                                      \
      ::shadelab::detail::checkFailed(                                                      \
          __FILE__, __LINE__,                                                               \
          ::shadelab::detail::describeBinary(#a " " #op " " #b, shadelab_va, shadelab_vb)); \
  } while (0)

#define SHADELAB_CHECK_EQ(a, b) SHADELAB_CHECK_OP(a, ==, b)
#define SHADELAB_CHECK_LT(a, b) SHADELAB_CHECK_OP(a, <, b)
#define SHADELAB_CHECK_LE(a, b) SHADELAB_CHECK_OP(a, <=, b)
#define SHADELAB_CHECK_GE(a, b) SHADELAB_CHECK_OP(a, >=, b)

#ifdef NDEBUG
#define SHADELAB_DCHECK(cond) \
  do {                        \
  } while (0)
#else
#define SHADELAB_DCHECK(cond) SHADELAB_CHECK(cond)
#endif

// Planted for tests/arch/sizes.sh, run with MAX_FUNCTION = 12: only long_function is too long.
// Braces in comments { and literals must not count: "{{{", '{', and /* } } */.
#include <string>

namespace planted {

struct Options {
  int a = 1;
  int b = 2;
};

class Short {
 public:
  int get() const {
    return a_;
  }

 private:
  int a_ = 0;
};

int long_function(int x) {
  std::string s = "{{{ not a block";
  char c = '{';
  /* } } */
  int y = x;
  if (y > 0) {
    y += 1;
  }
  for (int i = 0; i < 3; ++i) {
    y *= 2;
  }
  return y + static_cast<int>(s.size()) + c;
}

enum class Kind { kA, kB };

int short_function(int x) {
  Options o{3, 4};
  return x + o.a;
}

}  // namespace planted

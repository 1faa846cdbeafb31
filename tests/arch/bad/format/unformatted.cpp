// Planted for arch:format-finds-violations: not as clang-format writes it.
int   f( int x ){return x;}

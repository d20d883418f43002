// The baseline of bench/startup.py: an empty C++ program linked against libstdc++ (with one use of
// it, so the library is loaded as it is for rbhd).
#include <iostream>

int main() {
  std::cout.flush();
  return 0;
}

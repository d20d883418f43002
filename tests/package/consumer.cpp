#include <rbhd/model/chapter.hpp>
#include <rbhd/rbhd.hpp>

#include <iostream>

int main() {
  const auto model = rbhd::chapter_example<double>(1.0);
  std::cout << "modes " << rbhd::modes(model).modes.size() << "\n";
}

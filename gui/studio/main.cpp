// softimpact-studio: placeholder until the desktop app lands (issue 6).
#include <cstdio>

int main() {
  std::puts("softimpact-studio: not implemented yet");
  return 1;
}

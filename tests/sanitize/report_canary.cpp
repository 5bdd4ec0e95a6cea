// Does one thing a sanitizer reports, chosen by argv[1]: "undefined" (a signed overflow) or
// "address" (a read past a heap block). The sanitizer suite runs it to show that a report ends
// the process with a failure, so "any report fails its test" holds for every test.
#include <cstdio>
#include <cstring>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  volatile int big = 2147483647;
  if (std::strcmp(argv[1], "undefined") == 0) {
    const int overflowed = big + 1;  // undefined behaviour: UBSan reports it
    std::printf("no report: %d\n", overflowed);
    return 0;
  }
  if (std::strcmp(argv[1], "address") == 0) {
    std::vector<int> v(4, 1);
    volatile int* p = v.data();
    std::printf("no report: %d\n", p[4 + (big & 0)]);  // one past the block: ASan reports it
    return 0;
  }
  return 2;
}

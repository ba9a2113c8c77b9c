/* Memo check 1 (section 4.1): s of non-zero length, not aligned with sHatBdyCmd.
 * Verifies: SSP-EQ-1, SSP-EQ-2, SSP-EQ-3, SSP-EQ-5, SSP-EQ-6, SSP-ABI-5 */
#include "memo_check.h"

int main(int argc, char **argv) { return argc == 2 && memo_check1(argv[1]) == 0 ? 0 : 1; }

#!/bin/sh
# check_readme_table.sh TABLE README - exit 0 if README contains the lines of
# TABLE (results.c's results_readme.md) as one contiguous block, else 1 with
# a message: the README's preset table must be the generated one.
set -u
table=${1:?usage: check_readme_table.sh TABLE README}
readme=${2:?usage: check_readme_table.sh TABLE README}
awk -v tf="$table" '
    BEGIN { while ((getline l < tf) > 0) t[++n] = l; if (n == 0) exit 2 }
    { r[++m] = $0 }
    END {
        for (i = 1; i + n - 1 <= m; i++) {
            for (k = 1; k <= n && r[i + k - 1] == t[k]; k++) ;
            if (k > n) exit 0
        }
        exit 1
    }' "$readme"
st=$?
if [ "$st" -ne 0 ]; then
    echo "check_readme_table: $readme does not contain the generated table $table (paste it in)" >&2
    exit 1
fi

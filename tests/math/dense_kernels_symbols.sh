#!/bin/sh
# dense_kernels_symbols.sh OBJECT…: the AVX2 dense kernels' object (math/dense_kernels_avx2.cpp,
# found among the objects given) must define no code under a name the baseline files could also
# define: every function or weak symbol it defines is in the renamed Eigen namespace
# (ndr_eigen_avx2::) or local to it. A name shared with the baseline would let the linker keep the
# AVX2 copy for baseline callers (dense_kernels.h).
set -eu
object=
for o in "$@"; do
  case $o in *dense_kernels_avx2*) object=$o ;; esac
done
[ -n "$object" ] || { echo "no dense_kernels_avx2 object (a build without it): nothing to check"; exit 0; }
[ -f "$object" ] || { echo "$object: no such file"; exit 1; }
nm "$object" >/dev/null
shared=$(nm -C --defined-only "$object" | awk '$2 ~ /^[TWVu]$/' | grep -v ' ndr_eigen_avx2::' |
  grep -v ' DW.ref.__gxx_personality_v0$' || true)
if [ -n "$shared" ]; then
  echo "symbols of $object outside ndr_eigen_avx2::"
  echo "$shared"
  exit 1
fi
echo "ok: $(nm --defined-only "$object" | wc -l) symbols, none shared"

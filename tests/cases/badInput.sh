# Shared by the tests/cases/badInput-*/run scripts: copy a small case, break
# one input, run isphFsiFoam and require that it stops before step one with a
# FOAM FATAL error whose text matches every given pattern.
#
#   expectRefusal <sed-expression on constant/sphProperties> <pattern>...
#
# The case is the hydrostatic tank at spacing 0.02 unless the script sets
# caseTutorial, caseSpacing and caseEndTime first (a case with a solid).

. "${ISPH_PROJECT_DIR:?}"/bin/tools/RunFunctions

makeCase()
{
    rm -rf case
    cp -r "$ISPH_PROJECT_DIR/tutorials/${caseTutorial:-hydrostaticTank}" case
    ( cd case && ./Allclean >/dev/null 2>&1
      echo "endTime ${caseEndTime:-0.004};" > system/testSettings
      echo "particleSpacing ${caseSpacing:-0.02};" > constant/testSettings
      blockMesh > log.blockMesh 2>&1 ) || return 1
}

expectRefusal()
{
    local edit="$1"; shift
    makeCase || { echo "could not make the case"; return 1; }
    sed -i "$edit" case/constant/sphProperties case/constant/testSettings
    ( cd case && isphFsiFoam > log.isphFsiFoam 2>&1 )
    local rc=$?
    cat case/log.isphFsiFoam
    echo "---- exit code $rc"
    [ $rc != 0 ] || { echo "FAIL: the run was not refused"; return 1; }
    grep -q "FOAM FATAL" case/log.isphFsiFoam || { echo "FAIL: no FOAM FATAL error"; return 1; }
    if grep -q "^Time = " case/log.isphFsiFoam
    then
        echo "FAIL: refused only after a time step"; return 1
    fi
    local p
    for p in "$@"
    do
        grep -qE -- "$p" case/log.isphFsiFoam || { echo "FAIL: message lacks /$p/"; return 1; }
    done
    echo "PASS: refused with a clear message"
}

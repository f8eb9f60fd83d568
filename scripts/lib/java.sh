# Sourced by the scripts that start Java: which Java they run, the same for all of them.
# JAVA_HOME names it, as for Maven, when it holds a bin/java; else the java on PATH.
java_bin="java"
if [ -n "${JAVA_HOME:-}" ] && [ -x "$JAVA_HOME/bin/java" ]; then
  java_bin="$JAVA_HOME/bin/java"
fi

# The feature release of that Java (17, 25, ...); empty when it cannot be read.
java_feature() {
  local v
  v="$("$java_bin" -XshowSettings:properties -version 2>&1 | sed -n 's/^ *java.specification.version = //p')"
  echo "${v%%.*}"
}

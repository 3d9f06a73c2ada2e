// Chart 2, the flat CD player of Boost.SML's simple benchmark, in Qt 6 SCXML (scxml/flat_*.scxml,
// compiled with qscxmlc), run in a QCoreApplication event loop:
//   cpp:  C++ datamodel (qt_flat_data.h); every transition sends the next event of the cycle to
//         the internal queue.
//   ecma: ecmascript datamodel (QJSEngine), the same chart.
//   null: null datamodel; slots connected to the five states count the transitions and submit
//         the next event (external).
#include "cd_player.h"
#include "flat_cpp.h"
#include "flat_ecma.h"
#include "flat_null.h"
#include "qt_flat_data.h"
#include "qt_run.h"

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"cpp", "ecma", "null"});
  QCoreApplication app(argc, argv);
  if (a.mode == 0) {
    FlatData dm;
    dm.n = a.n;
    FlatCpp sm;
    sm.setDataModel(&dm);
    peers::QtRun r = peers::runQt(app, sm);
    return peers::report(a.n, r.finished ? dm.count : -1, r.elapsed);
  }
  if (a.mode == 1) {
    FlatEcma sm;
    sm.setInitialValues({{QStringLiteral("n"), a.n}});
    peers::QtRun r = peers::runQt(app, sm);
    long long count = sm.dataModel()->scxmlProperty(QStringLiteral("count")).toLongLong();
    return peers::report(a.n, r.finished ? count : -1, r.elapsed);
  }
  FlatNull sm;
  FlatData names;  // only for next(), the cycle's event names
  const QString done = QStringLiteral("done");
  long long entries = 0;  // the initial entry of Empty, then one per transition
  bool submitted = false;
  auto entered = [&](bool active) {
    if (!active) return;
    ++entries;
    sm.submitEvent(entries <= a.n ? names.next() : done);
    submitted = true;
  };
  for (const char* s : {"Empty", "Open", "Stopped", "Playing", "Paused"}) {
    sm.connectToState(QString::fromLatin1(s), &app, entered);
  }
  peers::QtRun r = peers::runQt(app, sm, &submitted);
  return peers::report(a.n, r.finished ? entries - 1 : -1, r.elapsed);
}

// Chart 1, the counter loop, in Qt 6 SCXML (scxml/counter_*.scxml, compiled with qscxmlc), run in
// a QCoreApplication event loop:
//   cpp:  C++ datamodel (qt_counter_data.h); Counter raises Continue/MaxReached (internal queue).
//   ecma: ecmascript datamodel (QJSEngine), the same chart.
//   null: null datamodel; a slot connected to Counter counts and submits the events (external).
#include "counter_cpp.h"
#include "counter_ecma.h"
#include "counter_null.h"
#include "qt_counter_data.h"
#include "qt_run.h"

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"cpp", "ecma", "null"});
  QCoreApplication app(argc, argv);
  if (a.mode == 0) {
    CounterData dm;
    dm.max = a.n;
    CounterCpp sm;
    sm.setDataModel(&dm);
    peers::QtRun r = peers::runQt(app, sm);
    return peers::report(a.n, r.finished ? dm.count : -1, r.elapsed);
  }
  if (a.mode == 1) {
    CounterEcma sm;
    sm.setInitialValues({{QStringLiteral("max"), a.n}});
    peers::QtRun r = peers::runQt(app, sm);
    long long count = sm.dataModel()->scxmlProperty(QStringLiteral("count")).toLongLong();
    return peers::report(a.n, r.finished ? count : -1, r.elapsed);
  }
  CounterNull sm;
  const QString next = QStringLiteral("Continue"), last = QStringLiteral("MaxReached");
  int value = 0;
  long long count = -1;
  bool submitted = false;
  sm.connectToState(QStringLiteral("Counter"), &app, [&](bool active) {
    if (!active) return;
    ++value;
    sm.submitEvent(value < a.n ? next : last);
    submitted = true;
  });
  sm.connectToState(QStringLiteral("Done"), &app, [&](bool active) {
    if (active) count = value;
  });
  peers::QtRun r = peers::runQt(app, sm, &submitted);
  return peers::report(a.n, r.finished ? count : -1, r.elapsed);
}

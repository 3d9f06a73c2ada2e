// The C++ datamodel of chart 2 (scxml/flat_cpp.scxml): its members are the chart's data, and
// qscxmlc compiles the chart's conditions and scripts into methods of this class.
#pragma once

#include <QScxmlCppDataModel>
#include <QString>

#include "cd_player.h"

class FlatData : public QScxmlCppDataModel {
  Q_OBJECT
  Q_SCXML_DATAMODEL
 public:
  // The name of the next event of the cycle; the QStrings are shared, not copied.
  QString next() {
    static const QString names[] = {QStringLiteral("open_close"), QStringLiteral("cd_detected"),
                                    QStringLiteral("play"),       QStringLiteral("pause"),
                                    QStringLiteral("end_pause"),  QStringLiteral("stop")};
    QString name = names[static_cast<int>(peers::kCycle[k])];
    k = peers::nextInCycle(k);
    return name;
  }
  int n = 0;
  long long count = 0;
  int k = 0;  // position of the next event in the cycle
};

// Real scans nobody here made (../shared/data): the Stanford bunny range scans and PCL's
// bun0/bun4 registration pair. Filled in below.
#include <QtTest/QtTest>

class TestIcpRealData : public QObject {
  Q_OBJECT
};

QTEST_APPLESS_MAIN(TestIcpRealData)
#include "test_icp_real_data.moc"

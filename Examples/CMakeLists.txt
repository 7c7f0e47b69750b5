# Examples are run by Examples/run.sh (Python) and, for the C++ one, built as a
# downstream project against the installed package by Testing/Python (see README).

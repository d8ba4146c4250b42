# Coin3D 4.0 (libcoin-dev, Open Inventor) as a backend, in float (SbRotation, SbMatrix) and double
# (SbDPRotation, SbDPMatrix) (backends/coin.hpp); libCoin is compiled, so it is linked.
orientcheck_add_backend(NAME coin HEADER backends/coin.hpp FIND_HEADER Inventor/SbRotation.h FIND_LIBRARIES Coin
                        BACKENDS orientcheck::backends::CoinBackend<float> orientcheck::backends::CoinBackend<double>
                        TEST tests/coin_adapter_test.cpp)

# OpenCV 4.6 (libopencv-dev) as a backend, in float and double (backends/opencv.hpp): cv::Quat<T>
# (opencv_core) and cv::Rodrigues (opencv_calib3d, checked by the adapter's unit tests).
orientcheck_add_backend(NAME opencv HEADER backends/opencv.hpp PACKAGE OpenCV CONFIG COMPONENTS core calib3d
                        TARGETS opencv_core opencv_calib3d
                        BACKENDS orientcheck::backends::OpenCVBackend<float> orientcheck::backends::OpenCVBackend<double>
                        TEST tests/opencv_adapter_test.cpp)

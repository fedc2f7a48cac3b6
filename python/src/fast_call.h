// A C++ function of an object and one argument as a CPython function (METH_FASTCALL) bound to
// that object: called without pybind11's dispatch, which costs some 100 ns a call (the type
// lookup of `self` by the hash of its name, the argument vectors it allocates), a fifth of a
// one-environment vector step. Errors reach Python as through a pybind11 binding: its
// registered translators, applied as its dispatcher applies them.
#pragma once

#include <Python.h>

#include <functional>

#include <pybind11/pybind11.h>

namespace cac::python {

namespace fast_call_detail {

namespace py = pybind11;

// What pybind11's dispatcher does with an exception a binding threw (pybind11.h, 2.10): the
// module-local translators, then the global ones (the module's own, pybind11's defaults).
inline void translate_current_exception() {
  try {
    throw;
  } catch (py::error_already_set& e) {
    e.restore();
    return;
  } catch (...) {
    if (py::detail::apply_exception_translators(
            py::detail::get_local_internals().registered_exception_translators)) {
      return;
    }
    if (py::detail::apply_exception_translators(
            py::detail::get_internals().registered_exception_translators)) {
      return;
    }
    PyErr_SetString(PyExc_SystemError, "an exception escaped every translator");
  }
}

// The object and its owner's reference (the function keeps the object alive), in a capsule that
// is the function's `self`.
template <class T>
struct Bound {
  T* object;
  PyObject* owner;
};

template <class T>
constexpr const char* kCapsule = "cac._cac.fast_call";

}  // namespace fast_call_detail

// owner.NAME as a function of one argument, positional or by the keyword ARG: Fn(self, arg), Fn
// a member function of T or a function of (T&, arg); self is the C++ object inside owner. NAME,
// ARG and DOC must outlive the module (string literals).
template <auto Fn, class T>
pybind11::object fast_method(const pybind11::object& owner, T& self, const char* name,
                             const char* arg, const char* doc) {
  namespace py = pybind11;
  using fast_call_detail::Bound;
  using fast_call_detail::kCapsule;
  static const char* const kFnName = name;
  static const char* const kArgName = arg;
  static PyMethodDef def{
      name,
      reinterpret_cast<PyCFunction>(
          reinterpret_cast<void (*)()>(+[](PyObject* capsule, PyObject* const* args,
                                           Py_ssize_t nargs, PyObject* kwnames) -> PyObject* {
            const Py_ssize_t nkw = kwnames != nullptr ? PyTuple_GET_SIZE(kwnames) : 0;
            const bool by_name =
                nargs == 0 && nkw == 1 &&
                PyUnicode_CompareWithASCIIString(PyTuple_GET_ITEM(kwnames, 0), kArgName) == 0;
            if (!(nargs == 1 && nkw == 0) && !by_name) {
              PyErr_Format(PyExc_TypeError, "%s() takes exactly one argument (%s)", kFnName,
                           kArgName);
              return nullptr;
            }
            auto* b = static_cast<Bound<T>*>(PyCapsule_GetPointer(capsule, kCapsule<T>));
            if (b == nullptr) return nullptr;
            try {
              return std::invoke(Fn, *b->object, py::handle(args[0])).release().ptr();
            } catch (...) {
              fast_call_detail::translate_current_exception();
              return nullptr;
            }
          })),
      METH_FASTCALL | METH_KEYWORDS, doc};
  auto* bound = new Bound<T>{&self, owner.inc_ref().ptr()};
  PyObject* capsule = PyCapsule_New(bound, kCapsule<T>, [](PyObject* c) {
    auto* b = static_cast<Bound<T>*>(PyCapsule_GetPointer(c, kCapsule<T>));
    Py_XDECREF(b->owner);
    delete b;
  });
  if (capsule == nullptr) {
    Py_DECREF(bound->owner);
    delete bound;
    throw py::error_already_set();
  }
  PyObject* f = PyCFunction_New(&def, capsule);
  Py_DECREF(capsule);
  if (f == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(f);
}

}  // namespace cac::python

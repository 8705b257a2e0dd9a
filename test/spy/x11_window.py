#!/usr/bin/python3
"""Small X11 helper for the lcm-spy test under Xvfb, where no window manager places or raises
windows. Uses libX11 and libXtst through ctypes (both are dependencies of the Java GUI runtime).

usage: x11_window.py list                      top-level mapped windows: "ID X Y WIDTHxHEIGHT NAME"
       x11_window.py double-click X Y          a left double-click at root coordinates (XTest)
       x11_window.py move NAME X Y             moves the mapped top-level window named NAME
The display is $DISPLAY. Exit status 1 when the display cannot be opened or NAME is not found.
"""
import ctypes
import ctypes.util
import sys
import time

IS_VIEWABLE = 2


class XWindowAttributes(ctypes.Structure):
    _fields_ = [("x", ctypes.c_int), ("y", ctypes.c_int), ("width", ctypes.c_int),
                ("height", ctypes.c_int), ("border_width", ctypes.c_int), ("depth", ctypes.c_int),
                ("visual", ctypes.c_void_p), ("root", ctypes.c_ulong), ("c_class", ctypes.c_int),
                ("bit_gravity", ctypes.c_int), ("win_gravity", ctypes.c_int),
                ("backing_store", ctypes.c_int), ("backing_planes", ctypes.c_ulong),
                ("backing_pixel", ctypes.c_ulong), ("save_under", ctypes.c_int),
                ("colormap", ctypes.c_ulong), ("map_installed", ctypes.c_int),
                ("map_state", ctypes.c_int), ("all_event_masks", ctypes.c_long),
                ("your_event_mask", ctypes.c_long), ("do_not_propagate_mask", ctypes.c_long),
                ("override_redirect", ctypes.c_int), ("screen", ctypes.c_void_p)]


def load(name):
    path = ctypes.util.find_library(name) or f"lib{name}.so.6"
    return ctypes.CDLL(path)


x11 = load("X11")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XDefaultRootWindow.restype = ctypes.c_ulong
x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
x11.XQueryTree.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.POINTER(ctypes.c_ulong),
                           ctypes.POINTER(ctypes.c_ulong),
                           ctypes.POINTER(ctypes.POINTER(ctypes.c_ulong)),
                           ctypes.POINTER(ctypes.c_uint)]
x11.XGetWindowAttributes.argtypes = [ctypes.c_void_p, ctypes.c_ulong,
                                     ctypes.POINTER(XWindowAttributes)]
x11.XFetchName.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.POINTER(ctypes.c_char_p)]
x11.XMoveWindow.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int]
x11.XRaiseWindow.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
x11.XFree.argtypes = [ctypes.c_void_p]
x11.XCloseDisplay.argtypes = [ctypes.c_void_p]


def toplevels(display):
    """(id, x, y, width, height, name) of the mapped children of the root window, bottom first."""
    root = x11.XDefaultRootWindow(display)
    root_ret, parent_ret = ctypes.c_ulong(), ctypes.c_ulong()
    children, count = ctypes.POINTER(ctypes.c_ulong)(), ctypes.c_uint()
    if not x11.XQueryTree(display, root, ctypes.byref(root_ret), ctypes.byref(parent_ret),
                          ctypes.byref(children), ctypes.byref(count)):
        return []
    windows = []
    for i in range(count.value):
        w = children[i]
        attrs = XWindowAttributes()
        if not x11.XGetWindowAttributes(display, w, ctypes.byref(attrs)):
            continue
        if attrs.map_state != IS_VIEWABLE:
            continue
        name = ctypes.c_char_p()
        title = ""
        if x11.XFetchName(display, w, ctypes.byref(name)) and name.value is not None:
            title = name.value.decode("utf-8", "replace")
            x11.XFree(name)
        windows.append((w, attrs.x, attrs.y, attrs.width, attrs.height, title))
    if count.value:
        x11.XFree(children)
    return windows


def double_click(display, x, y):
    xtst = load("Xtst")
    xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int,
                                          ctypes.c_int, ctypes.c_ulong]
    xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int,
                                          ctypes.c_ulong]
    xtst.XTestFakeMotionEvent(display, -1, x, y, 0)
    x11.XSync(display, 0)
    time.sleep(0.2)
    for _ in range(2):
        xtst.XTestFakeButtonEvent(display, 1, 1, 0)
        xtst.XTestFakeButtonEvent(display, 1, 0, 0)
        x11.XSync(display, 0)
        time.sleep(0.05)


def main(argv):
    if len(argv) < 2 or argv[1] not in ("list", "double-click", "move"):
        print(__doc__.strip().splitlines()[3], file=sys.stderr)
        return 2
    display = x11.XOpenDisplay(None)
    if not display:
        print("x11_window: cannot open the display ($DISPLAY)", file=sys.stderr)
        return 1
    try:
        if argv[1] == "list":
            for w, x, y, width, height, name in toplevels(display):
                print(f"{w:#x} {x} {y} {width}x{height} {name}")
        elif argv[1] == "double-click":
            double_click(display, int(argv[2]), int(argv[3]))
        else:
            name, x, y = argv[2], int(argv[3]), int(argv[4])
            found = [w for w in toplevels(display) if w[5] == name]
            if not found:
                print(f"x11_window: no mapped top-level window named {name!r}", file=sys.stderr)
                return 1
            for w in found:
                x11.XMoveWindow(display, w[0], x, y)
                x11.XRaiseWindow(display, w[0])
            x11.XSync(display, 0)
    finally:
        x11.XCloseDisplay(display)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

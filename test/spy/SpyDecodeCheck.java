// Decodes every event of an lcm-logger log the way lcm-spy does: the fingerprint (the first 8 bytes
// of the message) is looked up in lcm.spy.LCMTypeDatabase, which scans the classpath for LCM types
// exactly as lcm-spy does at start-up, and the message is decoded through the type's DataInput
// constructor. Run as a single-file source program (Java 11+), with lcm-spy's classpath:
//
//   java -cp lcm.jar:jchart2d.jar:concord_lcmtypes.jar test/spy/SpyDecodeCheck.java LOG
//
// Prints, per channel, the type lcm-spy shows in its Type column, the message count and the count it
// shows under Undecodable. Exit status 0 when every channel has a type and every message decodes,
// 1 otherwise, 2 on bad usage or an unreadable log. LCM_SELF_TEST (LCM's own start-up message, of no
// LCM type; lcm-spy shows it as "??" and undecodable too) is listed but not held against the log.
import java.io.DataInput;
import java.io.EOFException;
import java.io.IOException;
import java.util.Map;
import java.util.TreeMap;
import lcm.lcm.LCMDataInputStream;
import lcm.logging.Log;
import lcm.spy.LCMTypeDatabase;

public class SpyDecodeCheck {
  static final String LCM_SELF_TEST = "LCM_SELF_TEST";

  static final class Channel {
    String type = null; // null: no type with this fingerprint on the classpath
    long count = 0;
    long undecodable = 0;
  }

  public static void main(String[] args) {
    if (args.length != 1) {
      System.err.println("usage: java -cp lcm.jar:jchart2d.jar:TYPES.jar SpyDecodeCheck.java LOG");
      System.exit(2);
    }
    LCMTypeDatabase types = new LCMTypeDatabase();
    Map<String, Channel> channels = new TreeMap<>();
    long events = 0;
    try {
      Log log = new Log(args[0], "r");
      while (true) {
        Log.Event event;
        try {
          event = log.readNext();
        } catch (EOFException end) {
          break;
        }
        if (event == null) break;
        events++;
        Channel c = channels.computeIfAbsent(event.channel, k -> new Channel());
        c.count++;
        try {
          LCMDataInputStream in = new LCMDataInputStream(event.data, 0, event.data.length);
          long fingerprint = in.readLong();
          in.reset();
          Class<?> cls = types.getClassByFingerprint(fingerprint);
          if (cls == null) {
            c.undecodable++;
            continue;
          }
          c.type = cls.getName();
          cls.getConstructor(DataInput.class).newInstance((DataInput) in);
        } catch (Exception e) {
          c.undecodable++;
        }
      }
      log.close();
    } catch (IOException e) {
      System.err.println("SpyDecodeCheck: " + args[0] + ": " + e);
      System.exit(2);
    }
    boolean ok = !channels.isEmpty();
    for (Map.Entry<String, Channel> e : channels.entrySet()) {
      Channel c = e.getValue();
      System.out.printf("%-28s %-32s %8d messages, %d undecodable%n", e.getKey(),
          c.type == null ? "(no type: not decoded)" : c.type, c.count, c.undecodable);
      if ((c.type == null || c.undecodable > 0) && !e.getKey().equals(LCM_SELF_TEST)) ok = false;
    }
    System.out.printf("%d events on %d channels: %s%n", events, channels.size(),
        ok ? "every channel decodes" : "NOT every channel decodes");
    System.exit(ok ? 0 : 1);
  }
}

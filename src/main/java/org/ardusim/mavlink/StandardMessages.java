package org.ardusim.mavlink;

import java.util.List;
import org.ardusim.mavlink.messages.Attitude;
import org.ardusim.mavlink.messages.AutopilotVersion;
import org.ardusim.mavlink.messages.BatteryStatus;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandInt;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.EkfStatusReport;
import org.ardusim.mavlink.messages.ExtendedSysState;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.GpsGlobalOrigin;
import org.ardusim.mavlink.messages.GpsRawInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.HomePosition;
import org.ardusim.mavlink.messages.LocalPositionNed;
import org.ardusim.mavlink.messages.MessageInterval;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionClearAll;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.MissionItem;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionItemReached;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.MissionRequestList;
import org.ardusim.mavlink.messages.MissionSetCurrent;
import org.ardusim.mavlink.messages.ParamRequestList;
import org.ardusim.mavlink.messages.ParamRequestRead;
import org.ardusim.mavlink.messages.ParamSet;
import org.ardusim.mavlink.messages.ParamValue;
import org.ardusim.mavlink.messages.PositionTargetGlobalInt;
import org.ardusim.mavlink.messages.RcChannels;
import org.ardusim.mavlink.messages.RcChannelsOverride;
import org.ardusim.mavlink.messages.RequestDataStream;
import org.ardusim.mavlink.messages.SetHomePosition;
import org.ardusim.mavlink.messages.SetMode;
import org.ardusim.mavlink.messages.SetPositionTargetGlobalInt;
import org.ardusim.mavlink.messages.SetPositionTargetLocalNed;
import org.ardusim.mavlink.messages.Statustext;
import org.ardusim.mavlink.messages.SysStatus;
import org.ardusim.mavlink.messages.SystemTime;
import org.ardusim.mavlink.messages.Timesync;
import org.ardusim.mavlink.messages.VfrHud;
import org.ardusim.mavlink.messages.Wind;

/** The list of every message definition in {@code messages}; add a new message here. */
final class StandardMessages {
    static final MessageRegistry REGISTRY = MessageRegistry.of(List.of(
            Heartbeat.DEF,
            SysStatus.DEF,
            SystemTime.DEF,
            SetMode.DEF,
            ParamRequestRead.DEF,
            ParamRequestList.DEF,
            ParamValue.DEF,
            ParamSet.DEF,
            GpsRawInt.DEF,
            GpsGlobalOrigin.DEF,
            Attitude.DEF,
            LocalPositionNed.DEF,
            GlobalPositionInt.DEF,
            RcChannels.DEF,
            RcChannelsOverride.DEF,
            MissionItem.DEF,
            MissionRequest.DEF,
            MissionSetCurrent.DEF,
            MissionCurrent.DEF,
            MissionRequestList.DEF,
            MissionCount.DEF,
            MissionClearAll.DEF,
            MissionItemReached.DEF,
            MissionAck.DEF,
            MissionRequestInt.DEF,
            MissionItemInt.DEF,
            RequestDataStream.DEF,
            VfrHud.DEF,
            CommandInt.DEF,
            CommandLong.DEF,
            CommandAck.DEF,
            SetPositionTargetLocalNed.DEF,
            SetPositionTargetGlobalInt.DEF,
            PositionTargetGlobalInt.DEF,
            Timesync.DEF,
            AutopilotVersion.DEF,
            BatteryStatus.DEF,
            HomePosition.DEF,
            SetHomePosition.DEF,
            MessageInterval.DEF,
            ExtendedSysState.DEF,
            Statustext.DEF,
            EkfStatusReport.DEF,
            Wind.DEF));

    private StandardMessages() {
    }
}
